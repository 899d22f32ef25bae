#include "ndrl/experiments/cartpole_transition.hpp"

#include <torch/torch.h>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/core/stats.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::experiments {

void CartpoleTransitionConfig::validate() const {
  require_cartpole_env(fit, "cartpole-transition, Fig. 3a-b");
  fit.validate();
  require(fit.model == train::ModelKind::sde, "model", enum_name(fit.model), "must be sde (the experiment trains the N-ODE, then the N-SDE on it)");
  require(eval_windows >= 2, "eval_windows", eval_windows, "must be >= 2");
  for (int t : time_indices)
    require(t >= 0 && t < fit.data.window, "time_indices", t, "must index a state of the window (0 .. data.window - 1)");
  require(bootstrap_resamples >= 10, "bootstrap_resamples", bootstrap_resamples, "must be >= 10");
  require(confidence > 0 && confidence < 1, "confidence", confidence, "must be in (0, 1)");
  require(sample_paths >= 1 && sample_paths <= eval_windows, "sample_paths", sample_paths, "must be in [1, eval_windows]");
}

CartpoleTransitionConfig resolve_cartpole_transition_config(const YAML::Node& yaml_in) {
  const YAML::Node yaml = expand_env_maps(yaml_in);
  CartpoleTransitionConfig config;
  const auto keys = read_env_keys(yaml, "stoch-cartpole");
  config.fit = train::fit_model_defaults(keys.env, keys.env_options);
  config.fit.model = train::ModelKind::sde;
  ConfigReader::read(yaml, "", config);
  config.validate();
  return config;
}

void run_cartpole_transition(const CartpoleTransitionConfig& c, const std::filesystem::path& out) {
  c.validate();
  const RunDir dir = RunDir::open(out, resolved_yaml_text(c), config_reresolver("cartpole-transition"));
  const Activity in_run(out.string());  // for the message of an interrupt
  log_to_file(dir.file("log.txt"));
  auto log = logger();
  log->info("cartpole-transition on {} (seed {}) into {}", c.fit.env, c.fit.seed, out.string());
  auto env = envs::make_env(c.fit.env, c.fit.env_options, c.fit.seed);
  const auto& spec = env->spec();

  // Each trained model is a step of the run (nn/resume.hpp), saved with the metrics so far as
  // soon as it is done, so a rerun resumes after it.
  MetricsLog metrics;
  const nn::ResumeDir steps(dir.checkpoints());

  // The stages, for the run's ETA: the models, the ensemble, then the evaluation.
  std::vector<bool> stage_done{steps.done("models")};
  if (c.ensemble) stage_done.push_back(steps.done("ensemble"));
  stage_done.push_back(false);
  progress::Stages stages(stage_done);
  train::FittedModels models(c.fit, spec);
  const bool models_fitted = steps.done("models");
  train::fit_or_load(models, *env, steps, "models", metrics, dir.file("metrics.csv"));
  if (!models_fitted) stages.finished();
  train::FitModelConfig ens_config = c.fit;
  ens_config.model = train::ModelKind::ens;
  std::unique_ptr<train::FittedModels> ensemble;
  if (c.ensemble) {
    ensemble = std::make_unique<train::FittedModels>(ens_config, spec);
    const bool fitted = steps.done("ensemble");
    train::fit_or_load(*ensemble, *env, steps, "ensemble", metrics, dir.file("metrics.csv"));
    if (!fitted) stages.finished();
  }

  // Fresh real windows from an independent stream; every model starts from their s_0 and
  // follows their actions.
  Rng eval_rng = Rng::derive(c.fit.seed, "eval.windows");
  auto eval_env = envs::make_env(c.fit.env, c.fit.env_options, Rng::derive(c.fit.seed, "eval.env").next_u64());
  const auto real = train::collect_random_windows(*eval_env, c.eval_windows, c.fit.data.window, eval_rng);
  const auto st = models.model().standardizer();
  torch::NoGradGuard no_grad;
  const auto real_std = st.obs_to_model(real.obs);  // [N, T, S], the paper's standardised units
  const auto act_std = st.act_to_model(real.actions);
  auto noise = nn::make_generator(Rng::derive(c.fit.seed, "eval.noise").next_u64());
  const int T = c.fit.data.window;
  std::vector<std::pair<std::string, at::Tensor>> paths{
      {"real", real_std},
      {"ode", models.get<dynamics::NeuralOde>()->rollout(real_std.select(1, 0), act_std, T, c10::nullopt)},
      {"sde", models.get<dynamics::NeuralSde>()->rollout(real_std.select(1, 0), act_std, T, noise)}};
  if (ensemble) {  // the ensemble works in raw units; its paths are standardised like the others
    auto& ens = *ensemble->get<dynamics::GaussianEnsemble>();
    std::vector<at::Tensor> steps{real.obs.select(1, 0)};
    for (int t = 0; t + 1 < T; ++t) {
      const auto& s = steps.back();
      const auto a = real.actions.select(1, t);
      steps.push_back(c.ensemble_sampling == EnsemblePrediction::gaussian ? ens.sample_elite_gaussian(s, a, noise).next_obs
                                                        : ens.random_elite_mean(s, a, noise).next_obs);
    }
    auto ens_std = st.obs_to_model(torch::stack(steps, 1));
    ens_std.select(1, 0).copy_(real_std.select(1, 0));  // t = 0 is the real state itself
    paths.emplace_back("ens", ens_std);
  }

  std::string paths_csv = "source,window,t";
  for (const auto& label : spec.obs_labels) paths_csv += "," + label;
  paths_csv += "\n";
  for (const auto& [source, p] : paths) {
    const auto a = p.contiguous();
    for (int w = 0; w < c.eval_windows; ++w)
      for (int t = 0; t < T; ++t) {
        std::vector<float> values;
        for (int d = 0; d < spec.obs_dim; ++d) values.push_back(a[w][t][d].item<float>());
        paths_csv += csv_row(source, w, t, values);
      }
  }
  write_file_atomic(dir.file("paths.csv"), paths_csv);

  Rng boot = Rng::derive(c.fit.seed, "eval.bootstrap");
  auto column = [&](const at::Tensor& p, int t, int d) {
    const auto v = p.select(1, t).select(1, d).to(torch::kDouble).contiguous();
    return std::vector<double>(v.data_ptr<double>(), v.data_ptr<double>() + v.numel());
  };
  std::string match = "model,dim,label,t_index,time_fraction,w1,w1_low,w1_high,w1_bootstrap_bias,energy,energy_low,energy_high\n";
  progress::Phase bar("distribution match (bootstrap)",
                      static_cast<double>((paths.size() - 1) * spec.obs_dim * c.time_indices.size()), "marginals");
  for (std::size_t m = 1; m < paths.size(); ++m) {
    for (int d = 0; d < spec.obs_dim; ++d) {
      for (int t : c.time_indices) {
        const auto x = column(real_std, t, d), y = column(paths[m].second, t, d);
        const auto w1 = stats::bootstrap(&stats::wasserstein1, x, y, c.bootstrap_resamples, c.confidence, boot);
        const auto en = stats::bootstrap(&stats::energy_distance, x, y, c.bootstrap_resamples, c.confidence, boot);
        match += csv_row(paths[m].first, d, spec.obs_labels[static_cast<std::size_t>(d)], t,
                         static_cast<double>(t) / (T - 1), w1.estimate, w1.low, w1.high, w1.bias, en.estimate, en.low,
                         en.high);
        log->info("{} {:<9} t={:>2}: W1 {:.4f} [{:.4f}, {:.4f}]  energy {:.4f}", paths[m].first,
                  spec.obs_labels[static_cast<std::size_t>(d)], t, w1.estimate, w1.low, w1.high, en.estimate);
        bar.advance();
      }
    }
  }
  write_file_atomic(dir.file("distribution_match.csv"), match);
  stages.finished();
  log->info("wrote {}, {}", dir.file("paths.csv").string(), dir.file("distribution_match.csv").string());
}

}  // namespace ndrl::experiments
