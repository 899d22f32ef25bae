#include "ndrl/experiments/cartpole_policy_in_model.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <sstream>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/dynamics/learned_env.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/nn/checkpoint.hpp"

namespace ndrl::experiments {

void CartpolePolicyInModelConfig::validate() const {
  require_cartpole_env(fit, "cartpole-policy-in-model, Fig. 3c");
  fit.validate();
  require(fit.model == train::ModelKind::sde, "model", enum_name(fit.model),
          "must be sde (the N-ODE is trained first, then the N-SDE on it)");
  require(!policies.empty(), "policies", "[]", "must name at least one of oracle, ode, sde, ens");
  sac.validate("sac");
  loop.validate("loop");
}

CartpolePolicyInModelConfig resolve_cartpole_policy_in_model_config(const YAML::Node& yaml_in) {
  const YAML::Node yaml = expand_env_maps(yaml_in);
  CartpolePolicyInModelConfig config;
  const auto keys = read_env_keys(yaml, "stoch-cartpole");
  config.fit = train::fit_model_defaults(keys.env, keys.env_options);
  config.fit.model = train::ModelKind::sde;
  ConfigReader::read(yaml, "", config);
  config.loop.seed = config.fit.seed;  // one seed for the whole run
  config.validate();
  return config;
}

void run_cartpole_policy_in_model(const CartpolePolicyInModelConfig& c, const std::filesystem::path& out) {
  c.validate();
  const RunDir dir = RunDir::open(out, resolved_yaml_text(c), config_reresolver("cartpole-policy-in-model"));
  const Activity in_run(out.string());  // for the message of an interrupt
  log_to_file(dir.file("log.txt"));
  auto log = logger();
  log->info("cartpole-policy-in-model on {} (seed {}) into {}", c.fit.env, c.fit.seed, out.string());
  auto env = envs::make_env(c.fit.env, c.fit.env_options, c.fit.seed);
  const auto& spec = env->spec();

  // The run's steps (nn/resume.hpp): the models (or another run's, reused) and one SAC policy
  // each, saved with the metrics so far when done.
  MetricsLog metrics;
  const nn::ResumeDir steps(dir.checkpoints());
  const nn::ResumeDir model_steps(c.models_from.empty() ? dir.checkpoints()
                                                        : std::filesystem::path(c.models_from) / "checkpoints");

  // The stages, for the run's ETA: each fit this run makes, then each policy.
  const bool uses_models = std::any_of(c.policies.begin(), c.policies.end(),
                                       [](PolicyEnv p) { return p == PolicyEnv::ode || p == PolicyEnv::sde; });
  const bool uses_ensemble = std::find(c.policies.begin(), c.policies.end(), PolicyEnv::ens) != c.policies.end();
  std::vector<bool> stage_done;
  if (c.models_from.empty()) {
    if (uses_models) stage_done.push_back(model_steps.done("models"));
    if (uses_ensemble) stage_done.push_back(model_steps.done("ensemble"));
  }
  for (const PolicyEnv p : c.policies) stage_done.push_back(steps.done("sac-" + std::string(enum_name(p))));
  progress::Stages stages(stage_done);

  std::unique_ptr<train::FittedModels> models, ensemble;
  for (const PolicyEnv p : c.policies) {
    if ((p == PolicyEnv::ode || p == PolicyEnv::sde) && !models) {
      models = std::make_unique<train::FittedModels>(c.fit, spec);
      const bool fitted = !c.models_from.empty() || model_steps.done("models");
      train::fit_or_load(*models, *env, model_steps, "models", metrics, dir.file("metrics.csv"), !c.models_from.empty());
      if (!fitted) stages.finished();
    }
    if (p == PolicyEnv::ens && !ensemble) {
      train::FitModelConfig ens_config = c.fit;
      ens_config.model = train::ModelKind::ens;
      ensemble = std::make_unique<train::FittedModels>(ens_config, spec);
      const bool fitted = !c.models_from.empty() || model_steps.done("ensemble");
      train::fit_or_load(*ensemble, *env, model_steps, "ensemble", metrics, dir.file("metrics.csv"),
                         !c.models_from.empty());
      if (!fitted) stages.finished();
    }
  }

  const std::uint64_t seed = c.fit.seed;
  std::string returns_csv = "policy,episode,return,length,seed\n";
  std::string summary_csv = "policy,mean_return,std_return,episodes,env_steps,updates\n";
  for (std::size_t i = 0; i < c.policies.size(); ++i) {
    const PolicyEnv kind = c.policies[i];
    const std::string policy = enum_name(kind);
    // The step holds the agent and its final evaluation's rows; builds before this one kept the
    // rows beside it, in returns-<policy>.csv, written after the agent.
    const std::string step = "sac-" + policy;
    const auto older_rows = dir.checkpoints() / ("returns-" + policy + ".csv");
    // One read of the step: its rows and the metrics log saved with it, taken only when the
    // policy finished (a step of an older build without its rows file ran again).
    std::string rows;
    MetricsLog saved;
    if (steps.done(step)) {
      nn::Checkpoint result;
      result.add_optional("returns", rows);
      steps.restore(step, result, &saved, dir.file("metrics.csv"));
      if (rows.empty() && std::filesystem::exists(older_rows)) rows = read_file(older_rows);
    }
    if (!rows.empty()) {
      log->info("policy {}: reusing the finished result in {}", policy, steps.file(step).string());
      metrics = std::move(saved);
    } else {
      const Activity training("SAC policy " + policy);
      const std::uint64_t policy_seed = Rng::derive(seed, "policy." + policy).next_u64();
      std::unique_ptr<envs::Env> train_env;
      auto real_for_resets = envs::make_env(c.fit.env, c.fit.env_options, policy_seed);
      if (kind == PolicyEnv::oracle) {
        train_env = std::move(real_for_resets);
      } else {
        std::shared_ptr<dynamics::TransitionModel> model =
            kind == PolicyEnv::ode   ? std::static_pointer_cast<dynamics::TransitionModel>(models->get<dynamics::NeuralOde>())
            : kind == PolicyEnv::sde ? std::static_pointer_cast<dynamics::TransitionModel>(models->get<dynamics::NeuralSde>())
                                     : std::static_pointer_cast<dynamics::TransitionModel>(ensemble->get<dynamics::GaussianEnsemble>());
        const bool sample =
            kind == PolicyEnv::sde || (kind == PolicyEnv::ens && c.ensemble_sampling == EnsembleStep::gaussian);
        train_env = std::make_unique<dynamics::LearnedEnv>(std::move(real_for_resets), model, envs::TaskOptions{},
                                                           sample, policy_seed);
      }
      auto eval_env = envs::make_env(c.fit.env, c.fit.env_options, Rng::derive(seed, "eval." + policy).next_u64());
      agents::Sac agent(agents::SacDims::from_env(spec), c.sac, Rng::derive(seed, "sac.init." + policy).next_u64());
      auto loop = c.loop;
      loop.seed = Rng::derive(seed, "sac.loop." + policy).next_u64();
      MetricsLog policy_metrics;
      log->info("policy {}: SAC in {} (up to {} episodes)", policy, train_env->spec().name, loop.n_episodes + 1);
      const auto result =
          agents::train_sac_cartpole(agent, *train_env, *eval_env, loop, &policy_metrics, "SAC in " + policy);
      for (const auto& row : policy_metrics.rows()) metrics.add(row.step, "sac-" + policy + "." + row.phase, row.metric, row.value);
      for (std::size_t e = 0; e < result.final_eval.returns.size(); ++e)
        rows += csv_row(policy, e, result.final_eval.returns[e], result.final_eval.lengths[e], seed);
      rows += csv_row("#summary", result.final_eval.mean_return, result.final_eval.std_return,
                      result.final_eval.returns.size(), result.env_steps, result.updates);
      nn::Checkpoint entries;
      agent.add_to(entries, "sac");  // as Sac::save, with the returns and the metrics
      entries.add("returns", rows);
      steps.save(step, entries, metrics, dir.file("metrics.csv"));
      stages.finished();
      log->info("policy {}: {} training steps, real-env return {:.1f} +- {:.1f} over {} episodes", policy,
                result.env_steps, result.final_eval.mean_return, result.final_eval.std_return,
                result.final_eval.returns.size());
    }
    std::istringstream in(rows);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("#summary,", 0) == 0)
        summary_csv += policy + "," + line.substr(9) + "\n";
      else
        returns_csv += line + "\n";
    }
  }
  write_file_atomic(dir.file("returns.csv"), returns_csv);
  write_file_atomic(dir.file("summary.csv"), summary_csv);
  log->info("wrote {} and {}", dir.file("returns.csv").string(), dir.file("summary.csv").string());
}

}  // namespace ndrl::experiments
