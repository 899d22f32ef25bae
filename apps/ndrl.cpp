// ndrl: the command-line program. Subcommands only parse their flags and dispatch.
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ndrl/core/build_info.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/gemm.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/core/run_status.hpp"
#include "ndrl/core/stats.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/envs/rollout.hpp"
#include "ndrl/experiments/fit_model.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/sweep/aggregate.hpp"
#include "ndrl/sweep/directory.hpp"
#include "ndrl/sweep/local.hpp"
#include "ndrl/sweep/slurm.hpp"
#include "ndrl/sweep/status.hpp"
#include "ndrl/nn/fused.hpp"
#include "plot.hpp"

namespace {

using namespace ndrl;

// Upper bound of --episodes: far beyond any experiment, well below where counters overflow.
constexpr int kMaxEpisodes = 10'000'000;

// env options from trailing key=value arguments, e.g. fluid_density=1
YAML::Node options_from(const std::vector<std::string>& assignments) {
  Config config;
  config.apply_overrides(assignments);
  return config.root();
}

int cmd_envs() {
  std::printf("%-26s %4s %4s %7s  %-12s %s\n", "name", "obs", "act", "dt_s", "masked", "description");
  for (const auto& entry : envs::env_entries()) {
    const auto env = envs::make_env(entry.name, 0);
    const auto& spec = env->spec();
    std::string masked = "-";
    if (!spec.masked_dims.empty()) {
      masked.clear();
      for (int d : spec.masked_dims) masked += (masked.empty() ? "" : ",") + std::to_string(d);
    }
    std::printf("%-26s %4d %4d %7.3f  %-12s %s\n", spec.name.c_str(), spec.obs_dim, spec.act_dim, spec.dt_s,
                masked.c_str(), entry.description.c_str());
  }
  std::printf("\nmasked: indices of the fully observed vector hidden by the POMDP mask\n");
  return 0;
}

struct RolloutArgs {
  std::string env = "all";
  int episodes = 10;
  std::string seed = "0";
  std::string policy = "random";
  std::string actions_csv;
  std::string trajectory_csv;
  std::vector<std::string> env_options;
};

int cmd_rollout(const RolloutArgs& args) {
  const std::vector<std::string> names =
      args.env == "all" ? envs::env_names() : std::vector<std::string>{args.env};
  if (args.env == "all" && (!args.actions_csv.empty() || !args.trajectory_csv.empty() || !args.env_options.empty()))
    throw BadInput("--actions, --trajectory and env options need one --env NAME, not 'all'");
  const YAML::Node options = options_from(args.env_options);
  const std::uint64_t seed = parse_u64("--seed", args.seed);
  if (args.episodes < 1 || args.episodes > kMaxEpisodes)
    throw_bad_value("episodes", std::to_string(args.episodes), ("must be in [1, " + std::to_string(kMaxEpisodes) + "]").c_str());
  if (!args.trajectory_csv.empty()) require_writable_file("--trajectory", args.trajectory_csv);
  std::printf("%-26s %8s %10s %10s %10s %10s\n", "env", "episodes", "mean_ret", "std_ret", "mean_len", "terminated");
  for (const auto& name : names) {
    auto env = envs::make_env(name, options, seed);
    envs::RolloutOptions ro;
    ro.episodes = args.episodes;
    ro.seed = seed;
    ro.policy = parse_enum<envs::RolloutPolicy>("--policy", args.policy);
    if (!args.actions_csv.empty()) {
      ro.policy = envs::RolloutPolicy::replay;
      ro.actions = envs::read_action_csv(args.actions_csv, env->spec().act_dim);
    }
    std::unique_ptr<envs::TrajectoryRecorder> recorder;
    if (!args.trajectory_csv.empty()) {
      // The recorded text, about 12 bytes a number, must fit in memory.
      const auto& spec = env->spec();
      require_fits_in_memory("episodes", std::to_string(args.episodes),
                             12.0 * args.episodes * spec.max_episode_steps * (spec.obs_dim + spec.act_dim + 5));
      recorder = std::make_unique<envs::TrajectoryRecorder>(env->spec());
    }
    const auto episodes = envs::run_rollouts(*env, ro, recorder.get());
    std::vector<double> returns, lengths;
    int terminated = 0;
    for (const auto& e : episodes) {
      returns.push_back(e.episode_return);
      lengths.push_back(e.length);
      terminated += e.terminated ? 1 : 0;
    }
    const double mean = stats::mean(returns), std = stats::population_std(returns);
    if (names.size() == 1) {
      for (const auto& e : episodes)
        std::printf("  episode %3d  return %12.4f  length %5d%s\n", e.episode, e.episode_return, e.length,
                    e.terminated ? "  terminated" : (e.truncated ? "  truncated" : ""));
    }
    std::printf("%-26s %8d %10.3f %10.3f %10.1f %10d\n", name.c_str(), args.episodes, mean, std, stats::mean(lengths),
                terminated);
    if (recorder) {
      write_file_atomic(args.trajectory_csv, recorder->text());
      std::printf("trajectory written to %s\n", args.trajectory_csv.c_str());
    }
  }
  return 0;
}

int cmd_doctor(int threads) {
  const BlasInfo blas = detect_blas();
  auto env_or = [](const char* name) {
    const char* v = std::getenv(name);
    return std::string(v ? v : "<unset>");
  };
  std::printf("ndrl doctor\n");
  std::printf("  LibTorch             %s (CPU kernels: %s)\n", torch_version().c_str(), torch_cpu_capability().c_str());
  std::printf("  MuJoCo               %s\n", mj_versionString());
  const auto& gemm = gemm::backend();
  std::printf("  GEMM backend         %s (%s; NDRL_GEMM=auto|onednn|openblas)\n", gemm.name.c_str(), gemm.reason.c_str());
  std::printf("  Fused layers         %s (no-grad MLPs as oneDNN matmuls with bias and activation; NDRL_FUSED=0 turns off)\n",
              nn::fused_inference_enabled() ? "on" : "off");
  std::printf("  bf16 products        %s (planning.precision: bf16)\n",
              nn::cpu_runs_bf16() ? "native (AVX512_BF16)" : "not native: bf16 is refused");
  std::printf("  BLAS                 %s\n", blas.vendor.c_str());
  std::printf("  BLAS library         %s\n", blas.library.c_str());
  if (!blas.openblas_config.empty()) {
    std::printf("  OpenBLAS config      %s\n", blas.openblas_config.c_str());
    std::printf("  OpenBLAS kernels     %s\n", blas.openblas_core.c_str());
  }
  std::printf("  OPENBLAS_CORETYPE    %s\n", env_or("OPENBLAS_CORETYPE").c_str());
  std::printf("  ATEN_CPU_CAPABILITY  %s%s\n", env_or("ATEN_CPU_CAPABILITY").c_str(),
              cpu_capability_set_by_ndrl() ? " (set by ndrl: LibTorch 1.13 keeps AVX-512 opt-in)" : "");
  std::printf("  threads              %d intra-op (LibTorch reports %d)\n", threads, torch_threads());
  std::printf("  assets               %s\n", data_path("assets/mjcf").c_str());
  const double gflops = measure_matmul_gflops(512, 1.0);
  std::printf("  matmul 512x512 fp32  %.1f GFLOP/s (through LibTorch, %d thread(s))\n", gflops, threads);
  // The planner's widest product on each backend.
  const double openblas = gemm::measure_gflops(gemm::Backend::openblas, 1700, 256, 256, 0.5);
  if (gemm.backend == gemm::Backend::onednn) {
    const double onednn = gemm::measure_gflops(gemm::Backend::onednn, 1700, 256, 256, 0.5);
    std::printf("  GEMM 1700x256x256    oneDNN %.1f GFLOP/s, OpenBLAS %.1f GFLOP/s (f32, %d thread(s))\n", onednn, openblas,
                threads);
  } else {
    std::printf("  GEMM 1700x256x256    OpenBLAS %.1f GFLOP/s (f32, %d thread(s))\n", openblas, threads);
    if (gemm.cpu_avx512)
      std::printf("\nWARNING: this CPU has AVX-512 but products run on OpenBLAS (%s): about half the rate.\n",
                  gemm.reason.c_str());
  }
  if (blas.is_reference) {
    std::printf("\nERROR: the generic reference BLAS is live; matrix products run ~30x slower.\n"
                "Install OpenBLAS: scripts/install-deps (or apt-get install libopenblas0-openmp).\n");
    return 1;
  }
  return 0;
}

struct FitModelArgs {
  std::string env = "stoch-cartpole";
  std::string model = "ode";
  int steps = 0;  // 0: not given
  std::string seed = "0";
  std::string out;
  std::vector<std::string> overrides;
};

int cmd_fit_model(const FitModelArgs& args) {
  Config config;
  config.apply_override("env=" + args.env);
  config.apply_override("model=" + args.model);
  config.apply_override("seed=" + std::to_string(parse_u64("--seed", args.seed)));
  if (args.steps > 0) config.apply_override("max_updates=" + std::to_string(args.steps));
  config.apply_overrides(args.overrides);
  const auto resolved = experiments::resolve_fit_model_config(config.root());
  const std::string out = args.out.empty() ? experiments::default_fit_model_dir(resolved).string() : args.out;
  experiments::run_fit_model(resolved, out);
  std::printf("trained %s model on %s: %s/metrics.csv, %s/checkpoints/model.pt\n", enum_name(resolved.model),
              resolved.env.c_str(), out.c_str(), out.c_str());
  return 0;
}

int cmd_run(const std::string& config_path, const std::string& out, const std::vector<std::string>& overrides) {
  Config config = Config::from_file(config_path);
  config.apply_overrides(overrides);
  progress::set_config_name(config_path);
  const auto dir = experiments::run_experiment(config, out);
  std::printf("run directory: %s\n", dir.c_str());
  return 0;
}

struct SweepArgs {
  std::string file;
  std::string launcher = "local";
  int jobs = 0;
  int cpus = 0;  // --cpus: each cell's CPUs in place of the sweep file's resources.cpus; 0 = the file's
  bool dry_run = false;
  std::string out;
  std::string dir;  // of `sweep status` and `sweep run-cell`
  int cell = 0;
  std::string cells;  // --cells
};

// `sweep status` takes the sweep directory or the sweep file, which names its default directory
// runs/sweeps/<name> (the one `ndrl sweep FILE` without --out uses).
std::filesystem::path sweep_dir_of(const std::string& arg) {
  if (!std::filesystem::is_regular_file(arg)) return arg;
  const auto dir = ndrl::sweep::default_sweep_dir(ndrl::sweep::read_sweep_file(arg));
  if (!std::filesystem::exists(dir / "sweep.yaml"))
    throw BadInput("sweep status: '" + arg + "' has no sweep directory at its default '" + dir.string() +
                   "' (not run yet, or run with --out: give that directory)");
  return dir;
}

int cmd_sweep(const SweepArgs& args, const std::string& log_level) {
  if (args.file.empty()) throw BadInput("sweep: give a sweep file (ndrl sweep SWEEP.yaml), or `ndrl sweep status DIR`");
  const auto spec = ndrl::sweep::read_sweep_file(args.file);
  const bool create = !(args.dry_run && args.launcher == "local");
  // A bad --cells exits 2 before the sweep directory is made.
  ndrl::sweep::parse_cell_selection(args.cells, static_cast<int>(ndrl::sweep::expand_sweep(spec).size()));
  // Each cell's config is checked as `ndrl run` would check it, before the sweep begins.
  const auto check = [](const Config& config) { experiments::prepare_experiment(config, "unused"); };
  auto sweep = ndrl::sweep::open_sweep(spec, args.out, create, check);
  // For this launch only: sweep.yaml in the directory keeps the file's resources.
  if (args.cpus > 0) sweep.spec.resources.cpus = args.cpus;
  if (args.launcher == "slurm") return ndrl::sweep::submit_sweep_slurm(sweep, {log_level, args.dry_run, args.cells});
  return ndrl::sweep::run_sweep_local(sweep, {args.jobs, log_level, args.dry_run, args.cells});
}

}  // namespace

int main(int argc, char** argv) {
  install_interrupt_handlers();  // SIGINT, SIGTERM: one line, exit 130 / 143, never inside a file write
  CLI::App app{"ndrl: model-based RL with neural ODE and SDE transition models (Han et al., TMLR 2025)"};
  app.require_subcommand(1);
  std::string threads_setting = "auto";
  std::string log_level = "info";
  bool quiet = false;
  app.add_option("--threads", threads_setting, "LibTorch intra-op threads: auto (1 per process) or N")
      ->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")->capture_default_str();
  app.add_flag("--quiet", quiet,
               "No progress on the console (on a terminal a live line with rate and ETA, otherwise a line every 30 s); "
               "log.txt keeps the plain lines");

  auto* envs_cmd = app.add_subcommand("envs", "List every environment with obs/action dims, dt and masked dims");

  RolloutArgs rollout;
  auto* rollout_cmd = app.add_subcommand(
      "rollout", "Run episodes with a fixed policy and print returns and lengths (random policy on every env by default)");
  rollout_cmd->add_option("--env", rollout.env, "Env name (see `ndrl envs`), or all")->capture_default_str();
  rollout_cmd->add_option("--episodes", rollout.episodes, "Episodes per env")->capture_default_str();
  rollout_cmd->add_option("--seed", rollout.seed, "Seed of the env streams and the random policy, in [0, 2^64)")
      ->capture_default_str();
  rollout_cmd->add_option("--policy", rollout.policy, "random (uniform in the action bounds) or zero")
      ->capture_default_str()
      ->check(CLI::IsMember({"random", "zero"}));
  rollout_cmd->add_option("--actions", rollout.actions_csv,
                          "Replay this action sequence in every episode (CSV: t,action_0,...; one row per step)");
  rollout_cmd->add_option("--trajectory", rollout.trajectory_csv,
                          "Write every step (episode,t,obs...,action...,reward,terminated,truncated) to this CSV");
  rollout_cmd->add_option("options", rollout.env_options, "Env options key=value (e.g. fluid_density=1)");

  FitModelArgs fit;
  auto* fit_cmd = app.add_subcommand(
      "fit-model",
      "Collect random-policy data from an env and train a transition model as the paper does (CartPole: "
      "its windows and schedule; MuJoCo: the warm-up and first model round); writes metrics.csv and a checkpoint");
  fit_cmd->add_option("--env", fit.env, "Env name (see `ndrl envs`)")->capture_default_str();
  fit_cmd->add_option("--model", fit.model, "ode, sde, lode, lsde or ens")->capture_default_str();
  fit_cmd->add_option("--steps", fit.steps, "Cap every training phase at N updates, N >= 1 (default: the paper's budget)")
      ->check(CLI::Range(1, 1'000'000'000));
  fit_cmd->add_option("--seed", fit.seed, "Seed of data, initialisation and training, in [0, 2^64)")->capture_default_str();
  fit_cmd->add_option("--out", fit.out, "Run directory (default runs/fit-<model>-<env>-<seed>)");
  fit_cmd->add_option("overrides", fit.overrides,
                      "Config overrides key=value, e.g. data.train_windows=2000 ode.width=64 env_options.fluid_density=1");

  experiments::SampleOptions sample;
  std::string sample_model_dir, sample_actions, sample_out, sample_seed = "0";
  auto* sample_cmd = app.add_subcommand(
      "sample",
      "Roll a trained model (a fit-model run directory) and the real env from the same reset states under the same "
      "actions; writes source,episode,t,obs_*,action_* rows");
  sample_cmd->add_option("--model", sample_model_dir, "Run directory of ndrl fit-model")->required();
  sample_cmd->add_option("--episodes", sample.episodes, "Paths to sample")->capture_default_str();
  sample_cmd->add_option("--horizon", sample.horizon, "States per path, the reset state included")->capture_default_str();
  sample_cmd->add_option("--seed", sample_seed, "Seed of resets, random actions and model noise, in [0, 2^64)")
      ->capture_default_str();
  sample_cmd->add_option("--actions", sample_actions,
                         "Replay this action CSV (t,action_0,...) instead of random actions; actions outside the env's "
                         "bounds are clipped to them, for the env and the model alike");
  sample_cmd->add_option("--out", sample_out, "Output CSV")->required();

  std::string run_config, run_out;
  std::vector<std::string> run_overrides;
  auto* run_cmd = app.add_subcommand(
      "run", "Run an experiment from a config file (its `experiment:` key) into a run directory; rerunning resumes");
  run_cmd->add_option("config", run_config, "Experiment config (YAML), e.g. configs/cartpole/transition.yaml")->required();
  run_cmd->add_option("overrides", run_overrides, "Config overrides key=value, e.g. seed=3 eval_windows=500");
  run_cmd->add_option("--out", run_out, "Run directory (default runs/<config name>-<seed>)");

  std::vector<std::string> plot_dirs;
  std::string plot_out;
  auto* plot_cmd = app.add_subcommand(
      "plot",
      "Draw an experiment's figures (PNG and PDF) and claims from one or more of its run directories (several: "
      "seeds). Given a sweep directory: its summary.csv, curves.csv and figures, then each experiment's own figures "
      "over the finished cells in <figures>/<experiment>/. Given several sweep directories (a grid in parts, "
      "such as Fig. 5's tiers) and --out: each experiment's figures over the finished cells of all of them, in "
      "<out>/<experiment>/");
  plot_cmd->add_option("run_dirs", plot_dirs,
                       "Run directories of one experiment, one sweep directory, or several sweep directories (with --out)")
      ->required();
  plot_cmd->add_option("--out", plot_out,
                       "Figure directory (default <first run dir>/figures, or <sweep dir>/figures; required with "
                       "several sweep directories)");

  SweepArgs sweep;
  auto* sweep_cmd = app.add_subcommand(
      "sweep",
      "Run an experiment over a grid of overrides (seeds, envs, methods) from a sweep file: one run directory per "
      "cell under the sweep directory, an index sweep.csv; on this machine (a process pool) or as one Slurm job "
      "array. Rerunning skips finished cells and resumes the rest; `ndrl plot SWEEP_DIR` aggregates the seeds");
  sweep_cmd->add_option("sweep_file", sweep.file, "Sweep file (YAML), e.g. configs/sweeps/cartpole-transition.yaml");
  sweep_cmd->add_option("--launcher", sweep.launcher, "local (a process pool here) or slurm (sbatch one job array)")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "slurm"}));
  sweep_cmd->add_option("--jobs", sweep.jobs,
                        "Local: cells at once, 1-256 (default: cores / resources.cpus, at least 1); each cell gets "
                        "max(1, min(resources.cpus, cores / jobs)) LibTorch threads")
      ->check(CLI::Range(1, 256));
  sweep_cmd->add_option("--cpus", sweep.cpus,
                        "Each cell's CPUs (LibTorch threads), 1-256, for this launch in place of the sweep file's "
                        "resources.cpus (default: the file's): local, the --jobs default becomes cores / cpus; "
                        "Slurm, --cpus-per-task. Threads change a cell's numbers (the same seed and thread count "
                        "give the same numbers); each run records its own")
      ->check(CLI::Range(1, 256));
  sweep_cmd->add_flag("--dry-run", sweep.dry_run,
                      "Print the cells and do nothing (slurm: write the script without submitting it)");
  sweep_cmd->add_option("--out", sweep.out, "Sweep directory (default runs/sweeps/<name>)");
  sweep_cmd->add_option("--cells", sweep.cells,
                        "Run (or submit) only these cell indices of sweep.csv, e.g. 4-7 or 0,2,5-6 (default: all)");
  sweep_cmd->require_subcommand(0, 1);
  auto* sweep_status_cmd = sweep_cmd->add_subcommand(
      "status", "Each cell's state from its run directory (a running cell: time so far, its epoch or stage and ETA "
      "and its progress line from status.yaml, or the last line it logged), with squeue/sacct's view of a submitted "
      "Slurm job");
  sweep_status_cmd
      ->add_option("dir", sweep.dir, "Sweep directory, or the sweep file (then its default directory runs/sweeps/<name>)")
      ->required();
  auto* sweep_cell_cmd = sweep_cmd->add_subcommand(
      "run-cell", "Run one cell of a sweep directory and record its status (what each launcher's task runs); "
      "exits 75 and touches nothing when another process holds the cell's run.lock");
  sweep_cell_cmd->add_option("dir", sweep.dir, "Sweep directory")->required();
  sweep_cell_cmd->add_option("cell", sweep.cell, "Cell index (sweep.csv)")->required();
  sweep_cell_cmd->group("");

  std::string status_dir;
  auto* status_cmd = app.add_subcommand(
      "status",
      "Where a run stands, from its files alone (any shell, any machine sharing the filesystem; the run is not "
      "disturbed): experiment, config and seed; running (its lock held), finished or stopped, with its last write; "
      "epoch, env steps and phase; the last evaluation return; the rate and the ETA. Exit 2 when the directory holds "
      "no run");
  status_cmd->add_option("run_dir", status_dir, "Run directory (ndrl run --out, a sweep cell, fit-model --out)")
      ->required();

  auto* doctor_cmd = app.add_subcommand(
      "doctor", "Report LibTorch, MuJoCo, the live BLAS, threads and a matmul GFLOP/s; exit 1 on the reference BLAS");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ndrl: %s (see --help)\n", e.what());
    return static_cast<int>(ExitCode::bad_input);
  }

  try {
    init_logging(log_level);
    progress::configure_from_env();
    progress::set_quiet(quiet);
    if (*status_cmd) return print_run_status(status_dir);
    const int threads = resolve_threads(threads_setting);
    configure_runtime(threads);
    set_provenance({build_commit(), gemm::backend().name, torch_cpu_capability(), threads});
    if (*envs_cmd) return cmd_envs();
    if (*rollout_cmd) return cmd_rollout(rollout);
    if (*doctor_cmd) return cmd_doctor(threads);
    if (*fit_cmd) return cmd_fit_model(fit);
    if (*run_cmd) return cmd_run(run_config, run_out, run_overrides);
    if (*plot_cmd) return apps::plot(plot_dirs, plot_out);
    if (*sweep_status_cmd) return ndrl::sweep::print_sweep_status(ndrl::sweep::load_sweep(sweep_dir_of(sweep.dir)));
    if (*sweep_cell_cmd)
      return ndrl::sweep::run_sweep_cell(ndrl::sweep::load_sweep(sweep.dir), sweep.cell, threads, log_level);
    if (*sweep_cmd) return cmd_sweep(sweep, log_level);
    if (*sample_cmd) {
      sample.actions_csv = sample_actions;
      sample.out = sample_out;
      sample.seed = parse_u64("--seed", sample_seed);
      experiments::run_sample(sample_model_dir, sample);
      std::printf("samples written to %s\n", sample_out.c_str());
      return 0;
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "ndrl: %s\n", e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ndrl: internal error: %s\n", e.what());
    return static_cast<int>(ExitCode::failure);
  }
  return 0;
}
