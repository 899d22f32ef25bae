// The peak memory of ReplayBuffer::resized at the size of MBPO's model pool: 6,000,000 rows of
// hopper's 11 observations and 3 actions (horizon 3: 3 x 100,000 rollouts x 20 refits an epoch)
// grown to 8,000,000 (horizon 4), as when the rollout horizon rises. Prints the process's peak
// resident memory before and after the resize (getrusage), one LibTorch thread.
#include <torch/torch.h>

#include <cstdio>

#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/core/process.hpp"

int main() {
  torch::set_num_threads(1);
  const std::int64_t rows = 6000000, block = 100000;
  ndrl::agents::ReplayBuffer pool(rows, 11, 3);
  for (std::int64_t i = 0; i < rows; i += block) {
    const auto obs = torch::rand({block, 11});
    pool.push_batch(obs, torch::rand({block, 3}), torch::rand({block}), obs, torch::zeros({block}, torch::kBool));
  }
  const double before = ndrl::peak_rss_mib();
  const auto grown = pool.resized(8000000);
  std::printf("rows %ld, peak before the resize %.0f MiB, after %.0f MiB\n", static_cast<long>(grown.size()), before,
              ndrl::peak_rss_mib());
}
