// Resuming a long fit in the middle (an ensemble on 512k transitions, a 500-epoch N-ODE): at an
// epoch boundary, at most once every `every_s` seconds of wall time, the fit writes one file,
// atomically, with the models and optimizers it changes, its own loop state, the generator and
// the metrics so far. A rerun that finds the file continues after the saved epoch and ends with
// the same numbers as an uninterrupted fit. The interval only decides when the file is written,
// never what is computed.
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ndrl/core/metrics.hpp"
#include "ndrl/nn/checkpoint.hpp"

namespace ndrl::train {

class FitResume {
 public:
  // The state of a fit's loop after an epoch: which phase, the next epoch, whether the phase
  // finished, its exact numbers by name (counters, losses, the stopper's state; a list, such as
  // one value a member, under one name) and tensors (e.g. best weights).
  struct LoopState {
    std::string phase;
    int next_epoch = 0;
    bool complete = false;
    std::map<std::string, std::vector<double>> values;
    std::vector<at::Tensor> tensors;
    std::string source;  // the file it was read from (for errors); empty for a state to save

    void set(const std::string& name, double value) { values[name] = {value}; }
    void set(const std::string& name, std::vector<double> list) { values[name] = std::move(list); }
    // The value (a list of one) or list saved under `name`; BadInput naming the file and the
    // entry when the save has none (it is another fit's).
    double scalar(const std::string& name) const;
    const std::vector<double>& list(const std::string& name) const;
  };

  // `owner`: what the fit changes (its modules and optimizers); copied, so the objects it
  // names must outlive this.
  FitResume(std::filesystem::path file, const nn::Checkpoint& owner, double every_s = 300.0);

  // When the file holds a save of `phase`: loads the owner's objects, the generator and the
  // metrics (the saved log replaces *metrics), and returns the loop state. Otherwise nullopt;
  // also (with a warning) for a save of a build before the named values, whose positional
  // numbers are not read: the fit then starts again from its beginning, which gives the same
  // numbers, as every fit is deterministic from the state before it.
  std::optional<LoopState> restore(const std::string& phase, at::Generator& gen, MetricsLog* metrics);

  // Writes the state when the interval has passed since the last write (or since this object
  // was made), or always with force.
  void save(const LoopState& state, at::Generator& gen, const MetricsLog* metrics, bool force = false);

  // Removes the file (the fit's final checkpoint has been written).
  void finish();

  const std::filesystem::path& file() const { return file_; }
  int saves() const { return saves_; }
  // Tests: throw an Error right after the n-th save, as if the process were killed there.
  void interrupt_after(int saves) { interrupt_after_ = saves; }

 private:
  std::filesystem::path file_;
  nn::Checkpoint owner_;
  double every_s_;
  double last_save_s_;
  int saves_ = 0;
  int interrupt_after_ = 0;
};

}  // namespace ndrl::train
