// A launcher's share of a sweep's work (its progress line): running cells by their fraction,
// resumed cells less what they had done before the launcher saw them.
#include <gtest/gtest.h>

#include "ndrl/sweep/detail.hpp"

namespace ndrl::sweep::detail {
namespace {

TEST(SweepWork, CountsOnlyWhatThisLauncherDoes) {
  SweepWork work(4);
  EXPECT_DOUBLE_EQ(work.total(), 4.0);
  EXPECT_DOUBLE_EQ(work.done(), 0.0);
  work.running(0, 0.5);  // resumed at half its epochs: half a cell is not this launcher's
  EXPECT_DOUBLE_EQ(work.total(), 3.5);
  EXPECT_DOUBLE_EQ(work.done(), 0.0);
  work.running(0, 0.75);
  EXPECT_DOUBLE_EQ(work.done(), 0.25);
  work.running(1, 0.0);  // a fresh cell
  work.running(1, 0.2);
  EXPECT_DOUBLE_EQ(work.done(), 0.45);
  work.finished(0);  // its remaining half
  EXPECT_DOUBLE_EQ(work.done(), 0.7);
  work.finished(2);  // never seen running (it ended before a look): a whole cell
  EXPECT_DOUBLE_EQ(work.done(), 1.7);
  work.finished(1);
  EXPECT_DOUBLE_EQ(work.done(), 2.5);
  EXPECT_DOUBLE_EQ(work.total(), 3.5) << "what a cell had done before stays out of the total";
}

TEST(SweepWork, AReportAtTheEndStaysBelowAWholeCell) {
  SweepWork work(1);
  work.running(0, 0.0);
  work.running(0, 1.0);  // the run's last epoch is done, its process not yet ended
  EXPECT_LT(work.done(), 1.0);
  work.finished(0);
  EXPECT_DOUBLE_EQ(work.done(), 1.0);
}

// What is left of a sweep (`ndrl sweep status`'s "left:" line), worked out by hand.
TEST(RemainingWork, RunningCellsByTheirEtaOthersByTheirGroupsFinishedSeeds) {
  using S = CellState;
  const std::vector<CellCost> cells{
      {"config=hopper/sac", S::done, 800.0, 1.0, std::nullopt},
      {"config=hopper/sac", S::done, 1000.0, 1.0, std::nullopt},
      {"config=hopper/sac", S::pending, std::nullopt, 0.0, std::nullopt},      // 900 (the mean)
      {"config=hopper/sde", S::done, 4000.0, 1.0, std::nullopt},
      {"config=hopper/sde", S::interrupted, std::nullopt, 0.25, std::nullopt}, // 4000 x 0.75 = 3000
      {"config=hopper/sde", S::running, std::nullopt, 0.5, 1234.0},            // its own ETA
      {"config=hopper/lsde", S::running, std::nullopt, 0.1, std::nullopt},     // no ETA, no finished seed
      {"config=hopper/lsde", S::pending, std::nullopt, 0.0, std::nullopt},
      {"config=walker2d/sac", S::failed, std::nullopt, 0.0, std::nullopt},
      {"config=hopper/ode", S::done, std::nullopt, 1.0, std::nullopt},         // a cost it could not tell
      {"config=hopper/ode", S::pending, std::nullopt, 0.0, std::nullopt},
  };
  const RemainingWork left = estimate_remaining(cells);
  EXPECT_DOUBLE_EQ(left.seconds, 900.0 + 3000.0 + 1234.0);
  EXPECT_EQ(left.cells, 3);
  EXPECT_DOUBLE_EQ(left.longest_s, 3000.0);
  EXPECT_DOUBLE_EQ(left.wall_s(1), 900.0 + 3000.0 + 1234.0);
  EXPECT_DOUBLE_EQ(left.wall_s(2), 3000.0);  // not 2567: no less than the longest cell
  const std::map<std::string, int> unmeasured{{"config=hopper/lsde", 2}, {"config=hopper/ode", 1}, {"config=walker2d/sac", 1}};
  EXPECT_EQ(left.unmeasured, unmeasured);
}

TEST(RemainingWork, ManyCellsAtOnceShareTheirTime) {
  const RemainingWork left = estimate_remaining({{"a", CellState::done, 100.0, 1.0, std::nullopt},
                                                 {"a", CellState::pending, std::nullopt, 0.0, std::nullopt},
                                                 {"a", CellState::pending, std::nullopt, 0.0, std::nullopt},
                                                 {"a", CellState::pending, std::nullopt, 0.5, std::nullopt}});
  EXPECT_DOUBLE_EQ(left.seconds, 250.0);
  EXPECT_DOUBLE_EQ(left.wall_s(2), 125.0);
}

TEST(RemainingWork, AFinishedSweepHasNothingLeft) {
  const RemainingWork left = estimate_remaining({{"all", CellState::done, 10.0, 1.0, std::nullopt}});
  EXPECT_EQ(left.cells, 0);
  EXPECT_DOUBLE_EQ(left.seconds, 0.0);
  EXPECT_TRUE(left.unmeasured.empty());
}

}  // namespace
}  // namespace ndrl::sweep::detail
