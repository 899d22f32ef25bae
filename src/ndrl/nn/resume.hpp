// How every run resumes. A run's resumable state is a set of named steps in one directory (the
// run's checkpoints/): a finished fit, a trained policy, one cell of a grid, an epoch of the
// MuJoCo loop. Each step is one file of named entries (a Checkpoint: modules, optimizers,
// tensors, counters, texts), written atomically when the step is done, with the run's metrics
// log so far in it when the step logs metrics. A rerun restores the steps whose files exist and
// runs the others; a step killed half-way left no file and runs again. (A long fit also saves
// its loop mid-way, under the step's name with ".partial": train/fit_resume.hpp.)
#pragma once

#include <filesystem>
#include <string>

#include "ndrl/core/metrics.hpp"
#include "ndrl/nn/checkpoint.hpp"

namespace ndrl::nn {

class ResumeDir {
 public:
  explicit ResumeDir(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const std::filesystem::path& dir() const { return dir_; }
  // The file of step `step` (a name such as "models", "sac-ode" or "cells/L1.2-ode").
  std::filesystem::path file(const std::string& step) const { return dir_ / (step + ".pt"); }
  bool done(const std::string& step) const;

  // Saves step `step`: first rewrites `metrics_file` (when given) with `metrics`, then writes
  // `entries` with the whole log in them. A step killed between the two writes left its rows in
  // the metrics file but no step file, and logs them again when it runs again: the log of a
  // rerun is taken from the steps (restore), never from the metrics file.
  void save(const std::string& step, Checkpoint entries, const MetricsLog& metrics,
            const std::filesystem::path& metrics_file = {}) const;
  // Saves step `step` with named entries only (no metrics).
  void save(const std::string& step, const Checkpoint& entries) const;

  // Loads step `step` into `entries`. With `metrics`, the log saved with the step replaces
  // *metrics; a step file of an older build holds none, and then *metrics becomes the rows of
  // `older_metrics_file` (when it exists), as those builds resumed.
  void restore(const std::string& step, Checkpoint& entries, MetricsLog* metrics = nullptr,
               const std::filesystem::path& older_metrics_file = {}) const;

  void remove(const std::string& step) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace ndrl::nn
