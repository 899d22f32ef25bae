#include "ndrl/sweep/directory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "ndrl/core/error.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/sweep/aggregate.hpp"
#include "ndrl/sweep/local.hpp"
#include "ndrl/sweep/slurm.hpp"
#include "ndrl/sweep/status.hpp"

namespace ndrl::sweep {
namespace {
namespace fs = std::filesystem;

// The check `ndrl sweep` gives the sweep library: each cell's config as `ndrl run` checks it.
void check_config(const Config& config) { experiments::prepare_experiment(config, "unused"); }

// A temporary folder holding two small configs, removed at the end of the test.
class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ndrl-sweep-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    write_file_atomic(dir_ / "a.yaml", "experiment: cartpole-transition\nenv: stoch-cartpole\n");
    write_file_atomic(dir_ / "b.yaml", "experiment: cartpole-transition\nenv: stoch-cartpole\neval_windows: 60\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  SweepSpec parse(const std::string& yaml) const { return parse_sweep(yaml, (dir_ / "s.yaml").string(), dir_); }
  std::string bad_input(const std::string& yaml) const {
    try {
      check_sweep_cells(expand_sweep(parse(yaml)), check_config);
    } catch (const BadInput& e) {
      return e.what();
    }
    return "<no error>";
  }

  fs::path dir_;
};

std::vector<std::string> names(const std::vector<SweepCell>& cells) {
  std::vector<std::string> out;
  for (const auto& c : cells) out.push_back(c.name);
  return out;
}

TEST_F(SweepTest, GridIsTheProductWithTheFirstAxisSlowest) {
  const auto cells = expand_sweep(parse("base: a.yaml\ngrid: {eval_windows: [10, 20], seed: [0, 1, 2]}\n"));
  EXPECT_EQ(names(cells), (std::vector<std::string>{"000-eval_windows-10_seed-0", "001-eval_windows-10_seed-1",
                                                    "002-eval_windows-10_seed-2", "003-eval_windows-20_seed-0",
                                                    "004-eval_windows-20_seed-1", "005-eval_windows-20_seed-2"}));
  EXPECT_EQ(cells[4].assignments(), (std::vector<std::string>{"eval_windows=20", "seed=1"}));
  EXPECT_EQ(cells[4].group(), "eval_windows=20");
  EXPECT_EQ(cells[1].group(), cells[2].group());
  EXPECT_EQ(cells[0].config, fs::weakly_canonical(dir_ / "a.yaml"));
}

TEST_F(SweepTest, ListedCellsCombineWithEveryGridPointAndNestedMapsSetLeaves) {
  const auto spec = parse(
      "base: a.yaml\n"
      "overrides: {eval_windows: 60, data: {train_windows: 300}}\n"
      "cells: [{ode: {width: 64}}, {ensemble: false, eval_windows: 70}]\n"
      "grid: {seed: [0, 1]}\n");
  const auto cells = expand_sweep(spec);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(names(cells), (std::vector<std::string>{"000-ode.width-64_seed-0", "001-ode.width-64_seed-1",
                                                    "002-ensemble-false_eval_windows-70_seed-0",
                                                    "003-ensemble-false_eval_windows-70_seed-1"}));
  // Later wins: the listed cell's eval_windows comes after the sweep's.
  EXPECT_EQ(cells[3].assignments(), (std::vector<std::string>{"eval_windows=60", "data.train_windows=300",
                                                              "ensemble=false", "eval_windows=70", "seed=1"}));
  EXPECT_EQ(cells[3].group(), "ensemble=false eval_windows=70");
  EXPECT_NO_THROW(check_sweep_cells(cells, check_config));
}

TEST_F(SweepTest, ConfigAxisVariesTheBaseFile) {
  const auto cells = expand_sweep(parse("grid: {config: [a.yaml, b.yaml], seed: [3]}\n"));
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[1].config, fs::weakly_canonical(dir_ / "b.yaml"));
  EXPECT_EQ(cells[1].name, "001-config-b_seed-3");
  EXPECT_EQ(cells[1].group(), "config=b");
  EXPECT_EQ(cells[1].assignments(), std::vector<std::string>{"seed=3"});
}

TEST_F(SweepTest, NoAxisGivesOneCellOfTheBase) {
  const auto cells = expand_sweep(parse("base: a.yaml\n"));
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].name, "000");
  EXPECT_EQ(cells[0].group(), "all");
}

TEST_F(SweepTest, BadInputNamesTheField) {
  EXPECT_NE(bad_input("base: a.yaml\ngrd: {seed: [0]}\n").find("unknown config key 'grd' (did you mean 'grid'?)"),
            std::string::npos);
  EXPECT_NE(bad_input("base: a.yaml\ngrid: {seed: 3}\n").find("field 'grid.seed' = 3: must be a non-empty list"),
            std::string::npos);
  EXPECT_NE(bad_input("base: a.yaml\nresources: {cpus: 0}\n").find("field 'resources.cpus' = 0"), std::string::npos);
  EXPECT_NE(bad_input("base: a.yaml\nresources: {cpu: 2}\n").find("did you mean 'resources.cpus'"), std::string::npos);
  EXPECT_NE(bad_input("base: nowhere.yaml\n").find("field 'base' = nowhere.yaml: must be a config file"),
            std::string::npos);
  EXPECT_NE(bad_input("grid: {seed: [0]}\n").find("has no config"), std::string::npos);
  EXPECT_NE(bad_input("base: a.yaml\ncells: [{seed: 1}]\ngrid: {seed: [0]}\n").find("set it in one of them"),
            std::string::npos);
  // Every cell's config is resolved up front: a typo in a grid key names the cell.
  const std::string typo = bad_input("base: a.yaml\ngrid: {sed: [0, 1]}\n");
  EXPECT_NE(typo.find("sweep cell 0 (sed=0): unknown config key 'sed'"), std::string::npos) << typo;
  EXPECT_NE(bad_input("base: a.yaml\ngrid: {eval_windows: [60, -1]}\n").find("sweep cell 1"), std::string::npos);
}

TEST(SweepCells, SelectionParsesRangesAndSinglesAndRefusesTheRest) {
  using ndrl::sweep::parse_cell_selection;
  EXPECT_EQ(parse_cell_selection("", 3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(parse_cell_selection("4-7", 8), (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(parse_cell_selection("0,2,5-6", 8), (std::vector<int>{0, 2, 5, 6}));
  EXPECT_EQ(parse_cell_selection("3", 4), (std::vector<int>{3}));
  for (const std::string text : {"8", "7-8", "a", "1,,2", "2,1", "3-1", "1-2,2", "-1", "1,", "1-", " 1"}) {
    try {
      parse_cell_selection(text, 8);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const ndrl::BadInput& e) {
      EXPECT_NE(std::string(e.what()).find("field '--cells' = " + text + ": must be cell indices in [0, 7]"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST_F(SweepTest, SweepDirectoryRefusesAnotherSweepAndReopensTheSame) {
  const auto spec = parse("base: a.yaml\ngrid: {seed: [0, 1]}\n");
  const auto out = (dir_ / "sweep").string();
  const Sweep first = open_sweep(spec, out, true, check_config);
  EXPECT_TRUE(is_sweep_dir(out));
  EXPECT_NO_THROW(open_sweep(spec, out, true, check_config));
  const Sweep loaded = load_sweep(out);
  EXPECT_EQ(names(loaded.cells), names(first.cells));
  try {
    open_sweep(parse("base: a.yaml\ngrid: {seed: [0, 1, 2]}\n"), out, true, check_config);
    FAIL() << "a different sweep was accepted";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("holds another sweep"), std::string::npos) << e.what();
  }
  const std::string index = read_file(dir_ / "sweep" / "sweep.csv");
  EXPECT_EQ(index.substr(0, index.find('\n')), "cell,dir,config,overrides,status,exit_code,attempt,elapsed_s");
  EXPECT_NE(index.find("\n1,cells/001-seed-1,"), std::string::npos) << index;
}

// A sweep of listed cells alone: its directory's sweep.yaml says `grid: {}`, and the directory
// reopens (sweep status, a resumed sweep) as it does with a grid.
TEST_F(SweepTest, ASweepOfListedCellsAloneReopens) {
  const auto spec = parse("base: a.yaml\ncells: [{seed: 0}, {seed: 1, eval_windows: 60}]\n");
  const auto out = (dir_ / "sweep").string();
  const Sweep first = open_sweep(spec, out, true, check_config);
  const Sweep loaded = load_sweep(out);
  EXPECT_EQ(names(loaded.cells), names(first.cells));
  EXPECT_EQ(loaded.cells.size(), 2u);
  EXPECT_NO_THROW(open_sweep(spec, out, true, check_config));
  // An empty grid with nothing else to run is still refused.
  EXPECT_NE(bad_input("base: a.yaml\ngrid: {}\n").find("field 'grid' = {}: must map at least one key"), std::string::npos);
}

TEST_F(SweepTest, SweepDirectoryKeepsItsConfigsAndMovesWithThem) {
  const auto spec = parse("grid: {config: [a.yaml, b.yaml], seed: [0]}\n");
  const fs::path out = dir_ / "sweep";
  const Sweep first = open_sweep(spec, out.string(), true, check_config);
  EXPECT_EQ(read_file(out / "configs" / "a.yaml"), read_file(dir_ / "a.yaml"));
  EXPECT_EQ(read_file(out / "configs" / "b.yaml"), read_file(dir_ / "b.yaml"));
  EXPECT_EQ(first.cells[1].config, out / "configs" / "b.yaml");
  // Neither sweep.yaml nor the index names where the configs or the directory were.
  for (const char* file : {"sweep.yaml", "sweep.csv"}) {
    const std::string text = read_file(out / file);
    EXPECT_EQ(text.find(dir_.string()), std::string::npos) << file << ":\n" << text;
  }
  EXPECT_NE(read_file(out / "sweep.yaml").find("config: [configs/a.yaml, configs/b.yaml]"), std::string::npos)
      << read_file(out / "sweep.yaml");
  EXPECT_NE(read_file(out / "sweep.csv").find("\n1,cells/001-config-b_seed-0,configs/b.yaml,"), std::string::npos);

  // Moved, with the original configs gone: it still opens, on its copies.
  const fs::path moved = dir_ / "elsewhere" / "sweep";
  fs::create_directories(moved.parent_path());
  fs::rename(out, moved);
  fs::remove(dir_ / "a.yaml");
  const Sweep loaded = load_sweep(moved);
  EXPECT_EQ(names(loaded.cells), names(first.cells));
  EXPECT_EQ(loaded.cells[0].config, moved / "configs" / "a.yaml");
  EXPECT_TRUE(fs::is_regular_file(loaded.cells[0].config));
  // Only the directory's copies count: a file of that name in the working directory does not.
  fs::remove(moved / "configs" / "b.yaml");
  const fs::path cwd = fs::current_path();
  fs::current_path(moved.parent_path());
  fs::create_directories("configs");
  write_file_atomic("configs/b.yaml", read_file(dir_ / "b.yaml"));
  std::string error = "<no error>";
  try {
    load_sweep(moved);
  } catch (const BadInput& e) {
    error = e.what();
  }
  fs::current_path(cwd);
  EXPECT_NE(error.find("field 'grid.config[1]' = configs/b.yaml: must be a config file"), std::string::npos)
      << error;
}

TEST_F(SweepTest, ResumingRefusesAConfigChangedSinceTheSweepBegan) {
  const auto spec = parse("base: a.yaml\ngrid: {seed: [0, 1]}\n");
  const auto out = (dir_ / "sweep").string();
  open_sweep(spec, out, true, check_config);
  // Comments and layout are not the config's content.
  write_file_atomic(dir_ / "a.yaml", "# the same\nexperiment:   cartpole-transition\nenv: stoch-cartpole\n");
  EXPECT_NO_THROW(open_sweep(spec, out, true, check_config));
  write_file_atomic(dir_ / "a.yaml", "experiment: cartpole-transition\nenv: stoch-cartpole\neval_windows: 70\n");
  try {
    open_sweep(spec, out, true, check_config);
    FAIL() << "a changed config was accepted";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("config " + fs::weakly_canonical(dir_ / "a.yaml").string() +
                                         " has changed since the sweep in"),
              std::string::npos)
        << e.what();
  }
  // The copy is what the cells run, unchanged.
  EXPECT_EQ(read_file(fs::path(out) / "configs" / "a.yaml"),
            "experiment: cartpole-transition\nenv: stoch-cartpole\n");
}

TEST_F(SweepTest, ConfigsOfOneFileNameInTwoFoldersStayApart) {
  // As configs/mujoco/swimmer/sac.yaml and configs/mujoco/hopper/sac.yaml: labelled by their path
  // below the folder holding both, so their cells are neither aggregated together nor copied
  // over each other.
  fs::create_directories(dir_ / "other");
  write_file_atomic(dir_ / "other" / "a.yaml", "experiment: cartpole-transition\nenv: det-cartpole\n");
  const auto spec = parse("grid: {config: [a.yaml, other/a.yaml], seed: [0, 1]}\n");
  const fs::path out = dir_ / "sweep";
  const Sweep sweep = open_sweep(spec, out.string(), true, check_config);
  EXPECT_EQ(names(sweep.cells), (std::vector<std::string>{"000-config-a_seed-0", "001-config-a_seed-1",
                                                          "002-config-other_a_seed-0", "003-config-other_a_seed-1"}));
  EXPECT_EQ(sweep.cells[0].group(), "config=a");
  EXPECT_EQ(sweep.cells[3].group(), "config=other/a");
  EXPECT_EQ(read_file(out / "configs" / "a.yaml"), read_file(dir_ / "a.yaml"));
  EXPECT_EQ(read_file(out / "configs" / "other" / "a.yaml"), read_file(dir_ / "other" / "a.yaml"));
  EXPECT_EQ(sweep.cells[2].config, out / "configs" / "other" / "a.yaml");
  EXPECT_EQ(names(load_sweep(out).cells), names(sweep.cells));
  EXPECT_EQ(load_sweep(out).cells[3].group(), "config=other/a");

  // Only a.yaml against a.yml cannot be told apart by path.
  write_file_atomic(dir_ / "a.yml", read_file(dir_ / "a.yaml"));
  try {
    open_sweep(parse("grid: {config: [a.yaml, a.yml]}\n"), (dir_ / "sweep2").string(), true, check_config);
    FAIL() << "a.yaml and a.yml were accepted";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("field 'grid.config[1]' = " + fs::weakly_canonical(dir_ / "a.yml").string() +
                                         ": must not differ from"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "sweep2"));
}

TEST_F(SweepTest, ADirectoryThatNamedItsConfigsByAbsolutePathIsUpgraded) {
  const auto spec = parse("base: a.yaml\ngrid: {seed: [0, 1]}\n");
  const fs::path out = dir_ / "sweep";
  // What sweeps wrote before they kept their configs: the spec with absolute paths.
  fs::create_directories(out / "cells");
  write_file_atomic(out / "sweep.yaml", spec.resolved_yaml());
  ASSERT_NE(read_file(out / "sweep.yaml").find(dir_.string()), std::string::npos);
  EXPECT_EQ(load_sweep(out).cells[0].config, fs::weakly_canonical(dir_ / "a.yaml"));  // still readable as it is
  const Sweep upgraded = open_sweep(spec, out.string(), true, check_config);
  EXPECT_EQ(read_file(out / "sweep.yaml").find(dir_.string()), std::string::npos) << read_file(out / "sweep.yaml");
  EXPECT_EQ(read_file(out / "configs" / "a.yaml"), read_file(dir_ / "a.yaml"));
  EXPECT_EQ(names(upgraded.cells), (std::vector<std::string>{"000-seed-0", "001-seed-1"}));
  EXPECT_EQ(upgraded.cells[1].config, out / "configs" / "a.yaml");
  EXPECT_NO_THROW(open_sweep(spec, out.string(), true, check_config));
}

TEST_F(SweepTest, CellStatusRoundTrips) {
  CellStatus s;
  s.state = CellState::failed;
  s.exit_code = 137;
  s.signal = 9;
  s.host = "node-3";
  s.pid = 4242;
  s.attempt = 2;
  s.started_unix = 1797000000.25;
  s.finished_unix = 1797000041.5;
  s.slurm_job = "12_3";
  write_cell_status(dir_ / "cell", s);
  const CellStatus r = read_cell_status(dir_ / "cell");
  EXPECT_EQ(r.state, CellState::failed);
  EXPECT_EQ(r.exit_code, 137);
  EXPECT_EQ(r.signal, 9);
  EXPECT_EQ(r.host, "node-3");
  EXPECT_EQ(r.pid, 4242);
  EXPECT_EQ(r.attempt, 2);
  EXPECT_EQ(r.started_unix, 1797000000.25);
  EXPECT_EQ(r.finished_unix, 1797000041.5);
  EXPECT_EQ(r.slurm_job, "12_3");
  EXPECT_EQ(read_cell_status(dir_ / "no-such-cell").state, CellState::pending);
  write_file_atomic(cell_status_path(dir_ / "cell"), "state: exploded\n");
  EXPECT_THROW(read_cell_status(dir_ / "cell"), BadInput);
}

// A resumed cell's status keeps its last attempt only; `sweep status` gives its whole run time,
// the epochs its run timed (metrics.csv), and says so. A cell of one attempt keeps its wall time.
TEST_F(SweepTest, StatusGivesAResumedCellItsWholeRunTime) {
  const Sweep sweep = open_sweep(parse("base: a.yaml\ngrid: {seed: [0, 1]}\n"), (dir_ / "sweep").string(), true,
                                 check_config);
  CellStatus s;
  s.state = CellState::done;
  s.host = "node-3";
  s.attempt = 3;
  s.started_unix = 1797000000;
  s.finished_unix = 1797000600;  // its last attempt: 10 min; its epochs: 30 + 60 min
  write_cell_status(sweep.cell_dir(sweep.cells[0]), s);
  write_file_atomic(sweep.cell_dir(sweep.cells[0]) / "metrics.csv",
                    "step,phase,metric,value\n5000,time,epoch_seconds,1800\n5000,time,model_seconds,9\n"
                    "10000,time,epoch_seconds,3600\n10000,fit,loss,0.5\n");
  s.attempt = 1;
  write_cell_status(sweep.cell_dir(sweep.cells[1]), s);
  testing::internal::CaptureStdout();
  print_sweep_status(sweep);
  const std::string out = testing::internal::GetCapturedStdout();
  auto row = [&](const std::string& name) {
    const auto at = out.find(name);
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  EXPECT_NE(row(sweep.cells[0].name)
                .find(" 90.0 min  elapsed: its epochs' times summed over 3 attempts (work lost to an interruption "
                      "left out)"),
            std::string::npos)
      << out;
  EXPECT_NE(row(sweep.cells[1].name).find(" 10.0 min"), std::string::npos) << out;
  EXPECT_EQ(row(sweep.cells[1].name).find("attempts"), std::string::npos) << out;
}

TEST_F(SweepTest, SlurmScriptHasTheArrayAndResources) {
  const auto spec = parse(
      "base: a.yaml\ngrid: {seed: [0, 1, 2, 3]}\n"
      "resources: {cpus: 2, mem: 3G, time: '01:00:00', partition: short, gpus: 1, max_parallel: 2}\n");
  const Sweep sweep = open_sweep(spec, (dir_ / "sweep").string(), false, check_config);
  const std::string script = slurm_script(sweep, {1, 3}, "/opt/ndrl/bin/ndrl", "info");
  for (const char* line : {"#SBATCH --array=0-1%2\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --mem=3G\n",
                           "#SBATCH --time=01:00:00\n", "#SBATCH --partition=short\n", "#SBATCH --gres=gpu:1\n",
                           "cells=(1 3)\n", "--threads \"${SLURM_CPUS_PER_TASK:-2}\"",
                           "sweep run-cell", "\"${cells[$SLURM_ARRAY_TASK_ID]}\""})
    EXPECT_NE(script.find(line), std::string::npos) << line << " missing from\n" << script;
  EXPECT_NE(script.find("#SBATCH --output=" + fs::absolute(dir_ / "sweep").string() + "/slurm/%A_%a.out"),
            std::string::npos);
  const std::string plain = slurm_script(open_sweep(parse("base: a.yaml\n"), (dir_ / "s2").string(), false, check_config), {0},
                                         "/opt/ndrl/bin/ndrl", "info");
  EXPECT_EQ(plain.find("--partition"), std::string::npos);
  EXPECT_EQ(plain.find("--gres"), std::string::npos);
}

// Four seeds with returns {1, 2, 3, 10}: mean 4, population std sqrt(50 / 4), IQM (2 + 3) / 2.
// The bootstrap distribution of the IQM is exact by enumerating the 4^4 resamples: 13/256 of
// them give 1 and 13/256 give 10 (both above 2.5%), so the 95% interval is [1, 10]; at 80% it
// is [1.5, 6.5] (cumulative 16.8% at 1.5, 83.2% below 6.5, 94.9% at 6.5); its mean is 3.4375.
TEST(SweepAggregate, SummaryMatchesAHandComputation) {
  std::vector<GroupedMetrics> cells;
  const double returns[] = {1, 2, 3, 10};
  for (int seed = 0; seed < 4; ++seed) {
    GroupedMetrics cell{"model=ode", {}};
    cell.metrics.scalars.emplace_back("return/ode", returns[seed]);
    cell.metrics.curves.push_back({"return", 0.0, returns[seed]});
    cell.metrics.curves.push_back({"return", 1.0, 2.0 * seed});
    cells.push_back(cell);
  }
  cells.push_back({"model=sde", {{{"return/ode", 7.0}}, {}}});
  SweepAggregate aggregate;
  const SweepSummary wide = summarise_cells(cells, aggregate);
  ASSERT_EQ(wide.summary.size(), 2u);
  const SummaryRow& r = wide.summary[0];
  EXPECT_EQ(r.group, "model=ode");
  EXPECT_EQ(r.metric, "return/ode");
  EXPECT_EQ(r.n_seeds, 4);
  EXPECT_DOUBLE_EQ(r.mean, 4.0);
  EXPECT_DOUBLE_EQ(r.std, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(r.iqm, 2.5);
  EXPECT_EQ(r.iqm_low, 1.0);
  EXPECT_EQ(r.iqm_high, 10.0);
  EXPECT_EQ(wide.summary[1].group, "model=sde");
  EXPECT_EQ(wide.summary[1].n_seeds, 1);
  EXPECT_EQ(wide.summary[1].iqm_low, 7.0);

  aggregate.confidence = 0.8;
  const SweepSummary narrow = summarise_cells(cells, aggregate);
  EXPECT_EQ(narrow.summary[0].iqm_low, 1.5);
  EXPECT_EQ(narrow.summary[0].iqm_high, 6.5);
  // Same seed, same numbers.
  EXPECT_EQ(summarise_cells(cells, aggregate).summary_csv(), narrow.summary_csv());

  ASSERT_EQ(wide.curves.size(), 2u);
  EXPECT_DOUBLE_EQ(wide.curves[1].x, 1.0);
  EXPECT_DOUBLE_EQ(wide.curves[1].mean, 3.0);              // 2 * (0 + 1 + 2 + 3) / 4
  EXPECT_DOUBLE_EQ(wide.curves[1].std, std::sqrt(5.0));    // 2 * sqrt(1.25)
  EXPECT_EQ(wide.summary_csv().substr(0, wide.summary_csv().find('\n')),
            "group,metric,n_seeds,mean,std,iqm,iqm_low,iqm_high");
}

TEST(SweepAggregate, ExtractsEachExperimentsResults) {
  const fs::path dir = fs::temp_directory_path() / ("ndrl-sweep-extract-" + std::to_string(::getpid()));
  write_file_atomic(dir / "config.yaml", "experiment: cartpole-policy-in-model\n");
  write_file_atomic(dir / "summary.csv", "policy,mean_return,std_return,episodes,env_steps,updates\n"
                                         "oracle,480.5,3,1000,1,1\node,120,4,1000,1,1\n");
  write_file_atomic(dir / "eval.csv", "env_steps,episode,return,length,seed\n1000,0,10,5,0\n1000,1,20,5,0\n2000,0,50,5,0\n");
  const CellMetrics m = extract_cell_metrics(dir);
  ASSERT_EQ(m.scalars.size(), 3u);
  EXPECT_EQ(m.scalars[0], (std::pair<std::string, double>{"return/oracle", 480.5}));
  EXPECT_EQ(m.scalars[1], (std::pair<std::string, double>{"return/ode", 120.0}));
  EXPECT_EQ(m.scalars[2], (std::pair<std::string, double>{"final_return", 50.0}));
  ASSERT_EQ(m.curves.size(), 2u);
  EXPECT_EQ(m.curves[0].metric, "return");
  EXPECT_EQ(m.curves[0].x, 1000.0);
  EXPECT_EQ(m.curves[0].y, 15.0);

  write_file_atomic(dir / "config.yaml", "experiment: cartpole-adaptation\n");
  fs::remove(dir / "eval.csv");
  write_file_atomic(dir / "adaptation.csv", "setting,pole_length,policy,seed,mean_return,std_return\n"
                                            "det,0.5,inverse-ode,0,300,5\ndet,2,inverse-ode,0,100,5\n");
  const CellMetrics a = extract_cell_metrics(dir);
  ASSERT_EQ(a.scalars.size(), 2u);
  EXPECT_EQ(a.scalars[1], (std::pair<std::string, double>{"return/inverse-ode/L=2", 100.0}));
  EXPECT_EQ(a.curves[1].metric, "return/inverse-ode");
  EXPECT_EQ(a.curves[1].x, 2.0);

  write_file_atomic(dir / "adaptation.csv", "setting,pole_length,policy\ndet,0.5,x\n");
  EXPECT_THROW(extract_cell_metrics(dir), BadInput);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ndrl::sweep
