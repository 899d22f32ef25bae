// The torch-facing tests run under the program's own runtime set-up (one intra-op thread, the
// malloc thresholds), so that they see the numbers `ndrl` itself would produce: results are
// reproducible for a given thread count, not across thread counts. LibTorch seeds its global
// generator from the OS at start-up; module constructors draw from it. Tests initialise what
// they train from their own generators (as `ndrl` does), and the global one is seeded here as
// well, so that a test which forgets still gives the same numbers on every run.
#include <gtest/gtest.h>

#include <torch/torch.h>

#include "ndrl/core/torch_runtime.hpp"

int main(int argc, char** argv) {
  ndrl::configure_runtime(ndrl::resolve_threads("auto"));
  torch::manual_seed(0);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
