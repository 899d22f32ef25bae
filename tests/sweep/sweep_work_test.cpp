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

}  // namespace
}  // namespace ndrl::sweep::detail
