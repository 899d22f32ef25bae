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

// A config with no finished seed yet: its unfinished seeds' timed epochs, worked out by hand.
TEST(RemainingWork, AConfigWithNoFinishedSeedGoesByTheEpochsItsSeedsHaveTimed) {
  using S = CellState;
  auto cell = [](std::string group, S state, std::vector<double> epoch_s, int epochs) {
    CellCost c{std::move(group), state, std::nullopt, 0.0, std::nullopt};
    c.epoch_s = std::move(epoch_s);
    c.epochs = epochs;
    return c;
  };
  const std::vector<CellCost> cells{
      // epoch 0 900 s; the later ones' median 790 (one paused epoch of 3,000 s does not drag it),
      // not growing: 15 epochs left at 790
      cell("sde", S::interrupted, {900, 800, 3000, 700, 780}, 20),
      cell("sde", S::pending, {}, 0),  // 900 + 19 x 790, its length from its group
      // later epochs 500, 600, 700, 800: growing on the line 400 + 100 u; epochs 5-19 left
      cell("mbpo", S::interrupted, {400, 500, 600, 700, 800}, 20),
      cell("mbpo", S::pending, {}, 0),  // 400 + the line over epochs 1-19
      cell("lsde", S::pending, {}, 0),  // nothing timed: not estimated
  };
  const RemainingWork left = estimate_remaining(cells);
  const double sde_rest = 15 * 790.0, sde_new = 900 + 19 * 790.0;
  const double mbpo_rest = 15 * 400.0 + 100.0 * (5 + 19) * 15 / 2, mbpo_new = 400 + 19 * 400.0 + 100.0 * 19 * 20 / 2;
  EXPECT_DOUBLE_EQ(left.seconds, sde_rest + sde_new + mbpo_rest + mbpo_new);
  EXPECT_EQ(left.cells, 4);
  EXPECT_EQ(left.from_epochs, 4);
  EXPECT_DOUBLE_EQ(left.longest_s, mbpo_new);
  EXPECT_EQ(left.unmeasured, (std::map<std::string, int>{{"lsde", 1}}));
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
