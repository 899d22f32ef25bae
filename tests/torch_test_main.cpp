// The torch-facing tests run under the program's own runtime set-up (one intra-op thread, the
// malloc thresholds), so that they see the numbers `ndrl` itself would produce: results are
// reproducible for a given thread count, not across thread counts.
#include <gtest/gtest.h>

#include "ndrl/core/torch_runtime.hpp"

int main(int argc, char** argv) {
  ndrl::configure_runtime(ndrl::resolve_threads("auto"));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
