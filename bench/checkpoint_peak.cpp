// The peak memory of a run's checkpoint of MBPO's model pool, written and read back: 6,000,000
// rows of hopper no-pos (10 observations, 3 actions; the pool at horizon 3), as the run's state
// file holds them. Each way runs in a child process of its own, whose peak resident memory
// (getrusage) it prints before and after; one LibTorch thread.
//   streamed:  ReplayBuffer::state() (the rows, no copy) and Checkpoint::save / load, which stream
//              the file;
//   in memory: a copy of the rows, Checkpoint::to_bytes() written whole, and from_bytes() of the
//              file read whole: what those two did before they streamed.
// Usage: checkpoint_peak [DIR] (default: the temporary directory); the file is removed at the end.
#include <sys/wait.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/nn/checkpoint.hpp"

namespace {

constexpr std::int64_t kRows = 6000000;
constexpr int kObs = 10, kAct = 3;

// The same rows in every child.
ndrl::agents::ReplayBuffer full_pool() {
  torch::manual_seed(7);
  ndrl::agents::ReplayBuffer pool(kRows, kObs, kAct);
  const std::int64_t block = 100000;
  for (std::int64_t i = 0; i < kRows; i += block) {
    const auto obs = torch::rand({block, kObs});
    pool.push_batch(obs, torch::rand({block, kAct}), torch::rand({block}), obs, torch::zeros({block}, torch::kBool));
  }
  return pool;
}

void in_child(const char* what, const std::function<void()>& work) {
  std::fflush(stdout);
  const pid_t child = ::fork();
  if (child == 0) {
    torch::set_num_threads(1);
    work();
    std::fflush(stdout);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::printf("%s: the child failed (status %d)\n", what, status);
}

void report(const char* what, double before) {
  std::printf("%-22s peak before %5.0f MiB, after %5.0f MiB: +%.0f MiB\n", what, before, ndrl::peak_rss_mib(),
              ndrl::peak_rss_mib() - before);
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : std::filesystem::temp_directory_path();
  const auto file = dir / ("checkpoint-peak-" + std::to_string(::getpid()) + ".pt");
  std::printf("%ld rows x (%d + %d + 1 + %d + 1) floats = %.0f MiB\n", static_cast<long>(kRows), kObs, kAct, kObs,
              kRows * (2 * kObs + kAct + 2) * 4.0 / (1 << 20));
  in_child("save, streamed", [&] {
    const auto pool = full_pool();
    const double before = ndrl::peak_rss_mib();
    auto state = pool.state();
    ndrl::nn::Checkpoint checkpoint;
    state.add_to(checkpoint, "model_pool");
    checkpoint.save(file);
    report("save, streamed:", before);
  });
  in_child("save, in memory", [&] {
    const auto pool = full_pool();
    const double before = ndrl::peak_rss_mib();
    auto s = pool.state();
    ndrl::agents::ReplayBuffer::State state{s.obs.clone(), s.action.clone(), s.reward.clone(), s.next_obs.clone(),
                                            s.mask.clone(), s.meta};
    ndrl::nn::Checkpoint checkpoint;
    state.add_to(checkpoint, "model_pool");
    ndrl::write_file_atomic(file.string() + ".b", checkpoint.to_bytes());
    report("save, in memory:", before);
  });
  std::printf("the two files are %s\n",
              ndrl::read_file(file) == ndrl::read_file(file.string() + ".b") ? "identical" : "DIFFERENT");
  std::filesystem::remove(file.string() + ".b");
  const auto load = [&](bool streamed) {
    ndrl::agents::ReplayBuffer pool(kRows, kObs, kAct);
    const double before = ndrl::peak_rss_mib();
    ndrl::agents::ReplayBuffer::State state;
    ndrl::nn::Checkpoint checkpoint;
    state.add_to(checkpoint, "model_pool");
    if (streamed)
      checkpoint.load(file);
    else
      checkpoint.from_bytes(ndrl::read_file(file), file.string());
    pool.restore(state);
    report(streamed ? "load, streamed:" : "load, in memory:", before);
  };
  in_child("load, streamed", [&] { load(true); });
  in_child("load, in memory", [&] { load(false); });
  std::filesystem::remove(file);
}
