// The one resume mechanism: named entries of every kind read back exactly, and steps of a run
// directory saved and restored with their metrics (nn/resume.hpp).
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <limits>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/resume.hpp"

namespace ndrl::nn {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("ndrl-resume-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(Checkpoint, CountersDoublesAndTextsReadBackExactlyByName) {
  std::int64_t big = std::numeric_limits<std::int64_t>::max(), negative = -7;
  double third = 1.0 / 3.0, tiny = 5e-324;
  std::string text("rows,with\nnewlines and a \0 byte", 31);
  Checkpoint save;
  // Registered in an order other than the names' so that a positional reading would fail.
  save.add("z.count", big);
  save.add("a.count", negative);
  save.add("m.third", third);
  save.add("b.tiny", tiny);
  save.add("text", text);
  const std::string bytes = save.to_bytes();

  std::int64_t got_big = 0, got_negative = 0;
  double got_third = 0, got_tiny = 0;
  std::string got_text = "unchanged";
  Checkpoint load;
  load.add("a.count", got_negative);
  load.add("text", got_text);
  load.add("b.tiny", got_tiny);
  load.add("z.count", got_big);
  load.add("m.third", got_third);
  load.from_bytes(bytes);
  EXPECT_EQ(got_big, big);
  EXPECT_EQ(got_negative, -7);
  EXPECT_EQ(bits(got_third), bits(1.0 / 3.0));
  EXPECT_EQ(bits(got_tiny), bits(5e-324));
  EXPECT_EQ(got_text.size(), 31u);
  EXPECT_EQ(got_text, text);
}

TEST(Checkpoint, AnOptionalTextAbsentFromTheFileIsLeftAsItWas) {
  std::int64_t n = 3;
  Checkpoint save;
  save.add("n", n);
  std::string text = "kept";
  Checkpoint load;
  load.add_optional("returns", text);
  load.from_bytes(save.to_bytes());
  EXPECT_EQ(text, "kept");
}

TEST(Checkpoint, AnEntryOfAnotherTypeIsRefusedNamingIt) {
  at::Tensor vector = torch::arange(3, torch::kLong);
  Checkpoint save;
  save.add("progress.env_steps", vector);
  std::int64_t steps = 0;
  Checkpoint load;
  load.add("progress.env_steps", steps);
  try {
    load.from_bytes(save.to_bytes(), "state-3.pt");
    FAIL() << "a three-element tensor was read as one counter";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("progress.env_steps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("state-3.pt"), std::string::npos) << e.what();
  }
}

TEST(ResumeDir, AStepIsDoneOnceSavedAndRestoresItsEntriesAndMetrics) {
  const auto dir = fresh_dir("steps");
  const ResumeDir steps(dir);
  EXPECT_FALSE(steps.done("cells/L1.2-ode"));
  MetricsLog metrics;
  metrics.add(1, "fit", "loss", 0.1);
  metrics.add(2, "fit", "loss", 1.0 / 7.0);
  std::string rows = "stochastic,1.2,ode,0,10.5\n";
  Checkpoint entries;
  entries.add("rows", rows);
  steps.save("cells/L1.2-ode", entries, metrics, dir / "metrics.csv");
  EXPECT_TRUE(steps.done("cells/L1.2-ode"));
  EXPECT_TRUE(fs::is_regular_file(dir / "cells" / "L1.2-ode.pt"));
  // The metrics file was rewritten with the log.
  EXPECT_EQ(MetricsLog::read(dir / "metrics.csv").size(), 2u);

  // A rerun whose metrics file holds rows a killed step logged after the save: the log comes
  // from the step, not from the file.
  MetricsLog longer = metrics;
  longer.add(3, "fit", "loss", 9.0);
  longer.write(dir / "metrics.csv");
  std::string got_rows;
  MetricsLog got;
  Checkpoint load;
  load.add("rows", got_rows);
  steps.restore("cells/L1.2-ode", load, &got, dir / "metrics.csv");
  EXPECT_EQ(got_rows, rows);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(bits(got.rows()[1].value), bits(1.0 / 7.0));
  fs::remove_all(dir);
}

TEST(ResumeDir, AStepOfAnOlderBuildWithoutMetricsTakesTheMetricsFile) {
  const auto dir = fresh_dir("older");
  const ResumeDir steps(dir);
  std::int64_t n = 5;
  Checkpoint entries;
  entries.add("n", n);
  steps.save("models", entries);  // as older builds saved a model: no metrics in it
  MetricsLog file_log;
  file_log.add(4, "ode", "train_loss", 0.25);
  file_log.write(dir / "metrics.csv");
  std::int64_t got_n = 0;
  MetricsLog got;
  got.add(0, "stale", "x", 1.0);
  Checkpoint load;
  load.add("n", got_n);
  steps.restore("models", load, &got, dir / "metrics.csv");
  EXPECT_EQ(got_n, 5);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got.rows()[0].metric, "train_loss");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ndrl::nn
