// `ndrl sweep status`: every cell's state, with Slurm's view where a job was submitted.
#pragma once

#include "ndrl/sweep/directory.hpp"

namespace ndrl::sweep {

// `ndrl sweep status DIR`: every cell's state (a running one with its time so far and its last
// log line), with Slurm's view where a job was submitted and squeue/sacct exist; refreshes
// sweep.csv. Returns 0.
int print_sweep_status(const Sweep& sweep);

}  // namespace ndrl::sweep
