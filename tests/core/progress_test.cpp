// The progress line's arithmetic and text against a fake clock, the run's ETA, and the
// status.yaml that `ndrl status` reads.
#include "ndrl/core/progress.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "ndrl/core/log.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/core/run_status.hpp"

namespace ndrl::progress {
namespace {

namespace fs = std::filesystem;

// A clock the test moves by hand; the console is quiet, so nothing is drawn.
class FakeClock : public ::testing::Test {
 protected:
  void SetUp() override {
    set_clock([this] { return t; });
    force_mode(Mode::quiet);
  }
  void TearDown() override {
    set_clock({});
    force_mode(std::nullopt);
  }
  double t = 1000.0;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ProgressArithmetic, RateAndEta) {
  const auto e = estimate(25, 75, 10);
  EXPECT_DOUBLE_EQ(e.rate, 2.5);
  ASSERT_TRUE(e.eta_s);
  EXPECT_DOUBLE_EQ(*e.eta_s, 30.0);
  EXPECT_FALSE(estimate(0, 100, 10).eta_s) << "nothing advanced: no rate to extrapolate";
  EXPECT_FALSE(estimate(5, 100, 0).eta_s);
  EXPECT_DOUBLE_EQ(*estimate(10, -3, 5).eta_s, 0.0) << "past the total: nothing left";
}

TEST(ProgressArithmetic, Durations) {
  EXPECT_EQ(format_duration(0), "0s");
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(185), "3m 05s");
  EXPECT_EQ(format_duration(2 * 3600 + 14 * 60 + 59), "2h 14m");
  EXPECT_EQ(format_duration(3 * 86400 + 2 * 3600), "3d 02h");
  EXPECT_EQ(format_duration(-1), "?");
  // A growing unit's increment: one decimal where whole seconds would print "0s".
  EXPECT_EQ(growth_text("epoch", 0.34), "(epochs growing by 0.3s each)");
  EXPECT_EQ(growth_text("epoch", 9.96), "(epochs growing by 10.0s each)");
  EXPECT_EQ(growth_text("epoch", 185), "(epochs growing by 3m 05s each)");
  EXPECT_EQ(format_rate(14.24), "14.2");
  EXPECT_EQ(format_rate(2.5), "2.50");
  EXPECT_EQ(format_rate(0.0123), "0.0123");
  EXPECT_EQ(format_rate(1234.4), "1234");
}

TEST_F(FakeClock, PhaseLineCountsFromItsStart) {
  Phase phase("ode fit", 100, "epochs");
  EXPECT_TRUE(contains(phase.line(), "ode fit: 0/100 epochs (0%)")) << phase.line();
  EXPECT_TRUE(contains(phase.line(), "ETA ?")) << "no rate before any advance: " << phase.line();
  t += 10;
  phase.update(25);
  const std::string line = phase.line();
  EXPECT_TRUE(contains(line, "25/100 epochs (25%)")) << line;
  EXPECT_TRUE(contains(line, "2.50 epochs/s")) << line;
  EXPECT_TRUE(contains(line, "elapsed 10s")) << line;
  EXPECT_TRUE(contains(line, "ETA 30s")) << line;
  t += 5;  // no update: the rate falls as time passes
  EXPECT_TRUE(contains(phase.line(), "1.67 epochs/s")) << phase.line();
  EXPECT_TRUE(contains(phase.line(), "ETA 45s")) << phase.line();
}

TEST_F(FakeClock, AnOpenEndedPhaseHasNoEta) {
  Phase phase("ensemble fit", 0, "epochs");  // until its holdout stops improving
  t += 4;
  phase.update(8);
  EXPECT_TRUE(contains(phase.line(), "ensemble fit: 8 epochs (until it stops improving), 2.00 epochs/s")) << phase.line();
  EXPECT_FALSE(contains(phase.line(), "ETA")) << phase.line();
}

TEST_F(FakeClock, ResumedPhaseRateCountsOnlyThisProcess) {
  Phase phase("ode fit", 200, "epochs", Share::none, 150);
  t += 20;
  phase.update(160);  // 10 epochs in 20 s, 40 to go
  EXPECT_TRUE(contains(phase.line(), "0.500 epochs/s")) << phase.line();
  EXPECT_TRUE(contains(phase.line(), "ETA 1m 20s")) << phase.line();
}

class RunEtaTest : public FakeClock {
 protected:
  void SetUp() override {
    FakeClock::SetUp();
    dir = fs::temp_directory_path() / ("ndrl-progress-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    fs::remove_all(dir);
    FakeClock::TearDown();
  }
  YAML::Node status() const { return YAML::LoadFile((dir / "status.yaml").string()); }
  fs::path dir;
};

// The sweep launcher's bar asks for a plain line every 10 min (its cells take hours); other
// phases keep plain_every(). In quiet mode the plain lines go to log.txt alone.
TEST_F(RunEtaTest, APhaseKeepsItsOwnPlainInterval) {
  if (plain_every_from_env()) GTEST_SKIP() << "NDRL_PROGRESS_EVERY is set: it overrides every phase's interval";
  log_to_file(dir / "log.txt");
  auto lines = [&] {
    std::ifstream in(dir / "log.txt");
    int n = 0;
    for (std::string line; std::getline(in, line);) n += contains(line, "sweep s: ") ? 1 : 0;
    return n;
  };
  t = 1e9;  // long after any earlier test's plain line
  Phase phase("sweep s", 10, "cells");
  EXPECT_DOUBLE_EQ(phase.plain_interval(), plain_every());
  phase.set_plain_every(600);
  t += 600;
  phase.update(1);  // 600 s after this phase began, and long after any earlier line: a line
  const int first = lines();
  ASSERT_EQ(first, 1);
  for (int i = 0; i < 19; ++i) {
    t += 30;  // 570 s in all: more than plain_every(), less than the phase's own interval
    phase.update(1);
  }
  EXPECT_EQ(lines(), first) << "no plain line before 600 s";
  t += 30;
  phase.update(2);
  EXPECT_EQ(lines(), first + 1) << "one line at 600 s";
}

TEST_F(RunEtaTest, EstimateUntilOneUnitHasFinished) {
  begin_run(dir, "experiment: mujoco-planning\nseed: 7\n");
  plan_run("epoch", 4, 0);
  {
    Phase steps("epoch 1/4 env steps", 100, "steps", Share::run);
    t += 10;
    steps.update(50);  // half an epoch in 10 s: 3.5 epochs to go at 0.05 a second
    EXPECT_TRUE(contains(steps.line(), "run: epoch 1/4, ETA 1m 10s (estimate until one epoch has finished)"))
        << steps.line();
    t += 10;
    steps.update(100);
  }
  unit_done(1);  // one epoch in 20 s; 3 to go
  EXPECT_EQ(run_eta_text(), "run: epoch 2/4, ETA 1m 00s");
  const auto s = status();
  EXPECT_EQ(s["experiment"].as<std::string>(), "mujoco-planning");
  EXPECT_EQ(s["seed"].as<std::string>(), "7");
  EXPECT_EQ(s["state"].as<std::string>(), "running");
  EXPECT_DOUBLE_EQ(s["run_eta_s"].as<double>(), 60.0);
  EXPECT_FALSE(s["run_eta_estimate"].as<bool>());
  set_field("env_steps", 100);
  end_run(dir, true);
  EXPECT_EQ(status()["state"].as<std::string>(), "finished");
  EXPECT_EQ(status()["env_steps"].as<double>(), 100);
  EXPECT_EQ(run_eta_text(), "") << "no run after its end";
}

// A first epoch that opens with a long model round (the N-SDE's first GAN fit) and then its
// env steps: the estimate is that epoch's time so far plus the rest of its steps at their own
// rate, times the epochs, not the round spread over the run's first 2%.
TEST_F(RunEtaTest, AnEstimateBeforeTheFirstUnitTakesTheSharingPhaseAtItsOwnRate) {
  begin_run(dir, "experiment: x\n");
  plan_run("epoch", 20, 0);
  {
    Phase round("gan", 5000, "iterations");
    t += 480;
    round.update(5000);
    EXPECT_TRUE(contains(round.line(), "run: epoch 1/20, ETA ? (estimate")) << round.line();
  }
  Phase steps("epoch 1/20 env steps", 5000, "steps", Share::run);
  t += 25;
  steps.update(100);  // 2% in 25 s: 1,225 s more for this epoch, which then took 1,730 s
  EXPECT_EQ(run_eta_text(), "run: epoch 1/20, ETA 9h 28m (estimate until one epoch has finished)")
      << "1,225 + 19 x 1,730 s = 34,095 s";
  EXPECT_NEAR(status()["run_rate_per_s"].as<double>(), 1.0 / 1730.0, 1e-12);
  end_run(dir, false);
}

TEST_F(RunEtaTest, ResumedRunCountsTheUnitsOfThisProcess) {
  begin_run(dir, "experiment: x\n");
  plan_run("epoch", 10, 6);  // 6 done before this process
  t += 30;
  unit_done(7);  // one epoch in 30 s here; 3 to go
  EXPECT_EQ(run_eta_text(), "run: epoch 8/10, ETA 1m 30s");
  end_run(dir, false);
  EXPECT_EQ(status()["state"].as<std::string>(), "stopped");
}

TEST_F(RunEtaTest, OnceASecondUnitHasFinishedTheFirstOneIsLeftOut) {
  begin_run(dir, "experiment: x\n");
  plan_run("epoch", 10, 0);
  t += 100;
  unit_done(1);  // the first epoch: warm-up and the first model round, 100 s
  EXPECT_EQ(run_eta_text(), "run: epoch 2/10, ETA 15m 00s") << "one epoch in 100 s, 9 to go";
  t += 20;
  unit_done(2);  // a later epoch, 20 s: 8 to go at 20 s each, not at the 60 s mean of both
  EXPECT_EQ(run_eta_text(), "run: epoch 3/10, ETA 2m 40s");
  t += 40;
  unit_done(4);  // 3 epochs in 60 s since the first one: 6 to go at 20 s each
  EXPECT_EQ(run_eta_text(), "run: epoch 5/10, ETA 2m 00s");
  end_run(dir, false);
}

// Each unit longer than the last by 10 s (an MBPO epoch refits on a growing pool): once 4 of
// them after the first have finished, the ETA sums the line through them instead of the mean.
TEST_F(RunEtaTest, GrowingUnitsFollowTheirTrend) {
  std::ofstream(dir / "config.yaml") << "experiment: x\n";  // a run directory, for read_run_report
  begin_run(dir, "experiment: x\n");
  plan_run("epoch", 10, 0);
  t += 100;
  unit_done(1);  // the first epoch, left out
  for (int done = 2; done <= 4; ++done) {
    t += 10.0 * done;  // epoch index done - 1 takes 10 + 10 (done - 1) s: 20, 30, 40
    unit_done(done);
  }
  EXPECT_EQ(run_eta_text(), "run: epoch 5/10, ETA 3m 00s") << "3 points: the mean, 30 s, for 6 epochs";
  t += 50;
  unit_done(5);  // epoch index 4: 50 s; epochs 5-9 on the line 10 + 10 i: 60 + 70 + 80 + 90 + 100
  EXPECT_EQ(run_eta_text(), "run: epoch 6/10, ETA 6m 40s (epochs growing by 10s each)");
  EXPECT_DOUBLE_EQ(status()["run_eta_s"].as<double>(), 400.0);
  EXPECT_DOUBLE_EQ(status()["run_unit_growth_s"].as<double>(), 10.0);
  EXPECT_DOUBLE_EQ(read_run_report(dir).run_unit_growth_s.value_or(0.0), 10.0) << "what `ndrl status` reads";
  end_run(dir, false);
}

TEST(UnitTrend, ALineItsNoiseAndTheirWeights) {
  const auto exact = unit_trend({{1, 15}, {2, 20}, {3, 25}, {4, 30}, {5, 35}});
  EXPECT_NEAR(exact.intercept, 10.0, 1e-12);
  EXPECT_NEAR(exact.slope, 5.0, 1e-12);
  EXPECT_NEAR(exact.slope_se, 0.0, 1e-12);
  EXPECT_TRUE(exact.growing);
  EXPECT_FALSE(unit_trend({{1, 15}, {2, 20}, {3, 25}}).growing) << "3 points are too few";
  // Flat with noise: slope -0.1 by hand (sum of (x - 3)(y - 20.4) = -1 over sum (x - 3)^2 = 10)
  const auto flat = unit_trend({{1, 20}, {2, 22}, {3, 19}, {4, 21}, {5, 20}});
  EXPECT_NEAR(flat.slope, -0.1, 1e-12);
  EXPECT_FALSE(flat.growing);
  // Rising, but not beyond noise: slope 3.8 by hand (sum (x - 2.5)(y - 30) = 19 over 5), its
  // standard error sqrt(289.8 / 2 / 5) = 5.38 from the residuals -4.3, 11.9, -10.9 and 3.3
  const auto noisy = unit_trend({{1, 20}, {2, 40}, {3, 21}, {4, 39}});
  EXPECT_NEAR(noisy.slope, 3.8, 1e-12);
  EXPECT_NEAR(noisy.slope_se, std::sqrt(289.8 / 2 / 5), 1e-9);
  EXPECT_FALSE(noisy.growing);
  // Units 2 and 3 finished together in 35 s: one point at 2.5 of 17.5 s a unit, weight 2, on
  // the line 5 + 5 i like the others
  const auto jump = unit_trend({{1, 10}, {2.5, 17.5, 2}, {4, 25}, {5, 30}});
  EXPECT_NEAR(jump.slope, 5.0, 1e-12);
  EXPECT_NEAR(jump.intercept, 5.0, 1e-12);
}

TEST(UnitTrend, SecondsLeftOnTheLine) {
  UnitTrend line;
  line.intercept = 10;
  line.slope = 5;
  EXPECT_DOUBLE_EQ(trend_seconds_left(line, 3, 0.5, 5), 0.5 * 25 + 30);
  EXPECT_DOUBLE_EQ(trend_seconds_left(line, 5, 0.0, 5), 0.0);
  line.intercept = -10;  // units 0-2 would take -10, -5 and 0 s: none counts below 0
  EXPECT_DOUBLE_EQ(trend_seconds_left(line, 0, 0.0, 4), 5.0);
}

TEST_F(RunEtaTest, StagesCountTheOnesDoneBefore) {
  begin_run(dir, "experiment: x\n");
  {
    Stages stages({true, false, false});  // the first stage was done by an earlier process
    t += 40;
    stages.finished();  // the second, in 40 s here
    EXPECT_EQ(run_eta_text(), "run: stage 3/3, ETA 40s");
  }
  end_run(dir, true);
}

// The run directory's lock: held while its RunDir lives, seen from this process and another,
// and not lost when this process looks at it (closing a descriptor of the lock file).
TEST_F(RunEtaTest, RunDirLockAndStatusStates) {
  const fs::path run = dir / "run";
  {
    const RunDir d = RunDir::open(run, "experiment: x\nseed: 1\n");
    EXPECT_TRUE(fs::exists(run / kRunLockFile));
    EXPECT_EQ(read_run_report(run).said_state, "running");
    EXPECT_TRUE(run_dir_locked(run));
    EXPECT_EQ(read_run_report(run).state, RunState::running);
    EXPECT_EQ(read_run_report(run).pid, static_cast<long>(::getpid()));
    const pid_t child = ::fork();
    if (child == 0) _exit(run_dir_locked(run) ? 0 : 1);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "another process sees this one holding the lock";
  }
  EXPECT_FALSE(run_dir_locked(run));
  const RunReport finished = read_run_report(run);
  EXPECT_EQ(finished.state, RunState::finished);
  EXPECT_EQ(finished.seed, "1");
  EXPECT_THROW(read_run_report(dir / "nothing"), std::exception);
}

}  // namespace
}  // namespace ndrl::progress
