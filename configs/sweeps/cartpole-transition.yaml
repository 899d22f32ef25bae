# The paper's transition-modelling grid (Fig. 3a-b, Appendix A): the full-budget experiment
# over seeds 0-3; `ndrl plot runs/sweeps/cartpole-transition` draws W1 and energy distance
# against time, mean +- std across seeds.
#   ndrl sweep configs/sweeps/cartpole-transition.yaml                     # this machine
#   ndrl sweep configs/sweeps/cartpole-transition.yaml --launcher slurm    # one job array
base: configs/cartpole/transition.yaml
grid:
  seed: [0, 1, 2, 3]
# One LibTorch thread per process is fastest for these sizes (design.md §1): one cpu per cell.
resources: {cpus: 1, mem: 4G, time: "12:00:00", max_parallel: 8}
