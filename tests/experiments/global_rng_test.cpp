// Every random stream is seeded from the config: LibTorch's global generator (seeded from the
// OS at start-up, and drawn from by every module constructor) must not reach any number a run
// writes. Each model kind is fitted twice on a tiny budget, the global generator seeded
// differently before each, and the two metrics files must agree to the last digit.
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ndrl/core/config.hpp"
#include "ndrl/experiments/fit_model.hpp"

namespace ndrl::experiments {
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The metrics.csv of a tiny fit-model run of `model`, after seeding the global generator.
std::string fit_metrics(const std::string& model, std::uint64_t global_seed, const fs::path& dir) {
  const Config config = Config::from_string("model: " + model +
                                            "\nseed: 4\nmax_updates: 12\n"
                                            "data: {train_windows: 64, val_windows: 32, gan_windows: 64,"
                                            " ensemble_transitions: 400}\n");
  const train::FitModelConfig c = resolve_fit_model_config(config.root());
  torch::manual_seed(global_seed);
  run_fit_model(c, dir);
  return read_text(dir / "metrics.csv");
}

}  // namespace

TEST(RandomStreams, FitModelNeverDrawsFromTheGlobalGenerator) {
  const fs::path tmp = fs::temp_directory_path() / ("ndrl-global-rng-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  for (const std::string model : {"ode", "sde", "lode", "lsde", "ens"}) {
    SCOPED_TRACE(model);
    const std::string first = fit_metrics(model, 1, tmp / (model + "-1"));
    const std::string second = fit_metrics(model, 2, tmp / (model + "-2"));
    EXPECT_GT(first.size(), std::string("step,phase,metric,value\n").size());  // it logged something
    EXPECT_EQ(first, second);
  }
  fs::remove_all(tmp);
}

}  // namespace ndrl::experiments
