#include "ndrl/loop/phases.hpp"

#include <malloc.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "ndrl/agents/batch_evaluation.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/envs/tensor_io.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::loop {

double energy_distance(const at::Tensor& x, const at::Tensor& y) {
  torch::NoGradGuard no_grad;
  const auto a = x.to(torch::kDouble), b = y.to(torch::kDouble);
  const double cross = torch::cdist(a, b).mean().item<double>();
  const double within_x = torch::cdist(a, a).mean().item<double>(), within_y = torch::cdist(b, b).mean().item<double>();
  return std::sqrt(std::max(0.0, 2.0 * cross - within_x - within_y));
}

EpochStreams epoch_streams(const RunState& s, int epoch) {
  const std::string name = "epoch." + std::to_string(epoch);
  return {nn::make_generator(Rng::derive_seed(s.seed, name + ".torch")), Rng::derive(s.seed, name)};
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void warm_up(RunState& s) {
  Rng rng = Rng::derive(s.seed, "warmup");
  s.env->reset(Rng::derive_seed(s.seed, "warmup.env"));
  const bool to_replay = s.config.method == Method::sac;
  const train::StepCallback push = [&](const envs::Obs& o, const envs::Action& a, const envs::StepResult& r) {
    if (to_replay) s.replay.push(o, a, r.reward, r.obs, r.terminated);
  };
  const auto& data = s.config.fit.data;
  train::warm_up(*s.env, data.warmup_train_steps, 0.0, data.window, s.stats, s.model_train, s.model_val, rng, push);
  train::warm_up(*s.env, data.warmup_val_steps, 1.0, data.window, s.stats, s.model_train, s.model_val, rng, push);
  logger()->info("warm-up: {} train and {} validation windows, {} replay transitions", s.model_train.size(),
                 s.model_val.size(), s.replay.size());
}

namespace {

void push_env_pool(RunState& s, const envs::Obs& o, const envs::Action& a, const envs::StepResult& r) {
  s.replay.push(o, a, r.reward, r.obs, r.terminated || (s.config.mbpo.truncation_is_terminal && r.truncated));
}

}  // namespace

void explore(RunState& s) {
  auto gen = nn::make_generator(Rng::derive_seed(s.seed, "explore.torch"));
  envs::Obs o = s.env->reset(Rng::derive_seed(s.seed, "explore.env"));
  for (int t = 0; t < s.config.mbpo.exploration_steps; ++t) {
    const auto a = envs::to_action(s.agent.act(envs::obs_row(o), agents::ActMode::stochastic, gen));
    const auto r = s.env->step(a);
    push_env_pool(s, o, a, r);
    o = r.terminated || r.truncated ? s.env->reset() : r.obs;
  }
  logger()->info("exploration: {} transitions in the env pool", s.replay.size());
}

void model_round(RunState& s, int epoch, at::Generator& gen) {
  s.models->train_round(s.model_train.all(), s.model_val.all(), {}, s.stats.snapshot(s.spec.act_dim), epoch, s.metrics,
                        gen);
}

ActionSource policy_actions(RunState& s) {
  return {[&s](int, const at::Tensor& obs, const nn::Standardizer&, at::Generator& gen) {
            return s.agent.act(obs, agents::ActMode::stochastic, gen);
          },
          {}};
}

ActionSource planner_actions(RunState& s) {
  auto model_state = std::make_shared<dynamics::ModelState>();
  dynamics::TransitionModel& model = s.models->model();
  return {[&s, &model, model_state](int t, const at::Tensor& obs, const nn::Standardizer& stats, at::Generator& gen) {
            torch::NoGradGuard no_grad;
            if (t == 0) *model_state = model.init(obs, gen);  // latent: z_0 ~ N(0, I)
            model_state->obs = obs;
            return s.planner->plan(model, *model_state, s.agent, stats, gen).action;
          },
          [&model, model_state](const at::Tensor& obs, const at::Tensor& a) {
            torch::NoGradGuard no_grad;
            // Latent models: z_{t+1} = F(a_t, z_t, o_t), deterministic, from the real o_t; the
            // others hold the real observation (the next step sets it anyway).
            *model_state = model.filter(*model_state, obs, a);
          }};
}

namespace {

// One episode from o, at most `cap` steps; returns its length.
int run_episode(RunState& s, const ActionSource& source, envs::Obs o, int cap, EpochStreams& streams,
                progress::Phase& steps_bar) {
  const auto& c = s.config;
  auto& gen = streams.gen;
  train::Episode ep;
  ep.obs.push_back(o);
  double episode_return = 0.0;
  agents::SacLosses sums;
  int updates = 0;
  for (int t = 0; t < cap; ++t) {
    s.stats.push(o);  // o_t, before it is normalised for this step
    const auto st = s.stats.snapshot(s.spec.act_dim);
    const auto obs = st.obs_to_model(envs::obs_row(o));  // [1, S]
    const at::Tensor a = source.act(t, obs, st, gen);
    const envs::Action action = envs::to_action(a);
    const auto r = s.env->step(action);
    if (source.after_step) source.after_step(obs, a);
    s.replay.push(o, action, r.reward, r.obs, r.terminated);
    ep.actions.push_back(action);
    ep.obs.push_back(r.obs);
    episode_return += r.reward;
    o = r.obs;
    steps_bar.advance();
    if (r.terminated || r.truncated) break;
    if (s.replay.size() > c.sac.batch) {
      auto batch = s.replay.sample(c.sac.batch, streams.rng);
      batch.obs = st.obs_to_model(batch.obs);
      batch.next_obs = st.obs_to_model(batch.next_obs);
      const auto l = s.agent.update(batch, gen);
      sums.critic_loss += l.critic_loss;
      sums.actor_loss += l.actor_loss;
      sums.entropy += l.entropy;
      ++updates;
    }
  }
  const int length = ep.length();
  s.progress.env_steps += length;
  s.progress.sac_updates += updates;
  ++s.progress.episodes;
  progress::set_field("env_steps", static_cast<double>(s.progress.env_steps));
  if (c.planning_model())
    train::store_episode(ep, c.fit.data.window, c.val_ratio, /*tail_to_train=*/true, s.model_train, s.model_val,
                         streams.rng);
  const auto at = s.progress.env_steps;
  if (s.planner && s.planner->comparison().plans > 0) {
    const auto& k = s.planner->comparison();
    s.metrics.add(at, "plan", "bf16_same_choice", static_cast<double>(k.same_choice) / static_cast<double>(k.plans));
    s.metrics.add(at, "plan", "bf16_value_lost", k.value_lost / static_cast<double>(k.plans));
    s.planner->reset_comparison();
  }
  s.metrics.add(at, "train", "episode_return", episode_return);
  s.metrics.add(at, "train", "episode_length", length);
  s.metrics.add(at, "train", "sac_updates", static_cast<double>(s.progress.sac_updates));
  if (updates > 0) {
    s.metrics.add(at, "sac", "critic_loss", sums.critic_loss / updates);
    s.metrics.add(at, "sac", "actor_loss", sums.actor_loss / updates);
    s.metrics.add(at, "sac", "entropy", sums.entropy / updates);
  }
  return length;
}

}  // namespace

std::string epoch_label(const RunState& s, int epoch) {
  return "epoch " + std::to_string(epoch + 1) + "/" + std::to_string(s.config.epochs);
}

void run_episodes(RunState& s, const ActionSource& source, int epoch, EpochStreams& streams) {
  progress::Phase bar(epoch_label(s, epoch) + " env steps", s.config.epoch_length, "steps", progress::Share::run);
  int steps = 0;
  bool first = true;
  while (steps < s.config.epoch_length) {
    const int cap = std::min(s.config.max_episode_steps, s.config.epoch_length - steps);
    const envs::Obs o =
        first ? s.env->reset(Rng::derive_seed(s.seed, "epoch." + std::to_string(epoch) + ".env")) : s.env->reset();
    first = false;
    steps += run_episode(s, source, o, cap, streams, bar);
  }
}

namespace {

// MBPO's refit of the ensemble on the env pool and its rollout into the model pool; returns the
// seconds the fit took.
double refit_and_roll_out(RunState& s, int horizon, EpochStreams& streams) {
  const auto fit_start = Clock::now();
  const auto pool = s.replay.state();
  const auto fit = s.models->ensemble_trainer().fit(
      dynamics::make_ensemble_data(pool.obs, pool.action, pool.reward, pool.next_obs), streams.gen);
  const double fit_s = seconds_since(fit_start);
  const auto rollout = agents::rollout_model(s.models->model(), s.agent, s.replay, *s.model_pool, s.task, horizon,
                                             s.config.mbpo.rollout_batch, streams.gen, streams.rng);
  const auto at = s.progress.env_steps;
  s.metrics.add(at, "mbpo", "ensemble_epochs", fit.epochs);
  s.metrics.add(at, "mbpo", "ensemble_holdout_mse",
                fit.holdout_mse.empty() ? 0.0 : *std::min_element(fit.holdout_mse.begin(), fit.holdout_mse.end()));
  s.metrics.add(at, "mbpo", "rollout_transitions", static_cast<double>(rollout.transitions));
  // Each refit and rollout leaves the heap holding freed blocks of sizes the next one may not
  // reuse (the fit's copies of a pool that grows by 250 rows each time, the rollout's shrinking
  // batches): hand them back, or the process keeps them all. Changes no number.
  ::malloc_trim(0);
  return fit_s;
}

}  // namespace

double run_mbpo_epoch(RunState& s, int epoch, EpochStreams& streams) {
  const auto& c = s.config;
  double fit_s = 0.0;
  const int horizon = agents::rollout_horizon(c.mbpo, epoch);
  const auto capacity = agents::model_pool_capacity(c.mbpo, horizon, c.epoch_length);
  if (!s.model_pool) s.model_pool = std::make_unique<agents::ReplayBuffer>(capacity, s.spec.obs_dim, s.spec.act_dim);
  if (s.model_pool->capacity() != capacity)
    s.model_pool = std::make_unique<agents::ReplayBuffer>(s.model_pool->resized(capacity));
  envs::Obs o = s.env->reset(Rng::derive_seed(s.seed, "epoch." + std::to_string(epoch) + ".env"));
  progress::Phase bar(epoch_label(s, epoch) + " env steps", c.epoch_length, "steps", progress::Share::run);
  std::int64_t epoch_updates = 0;
  double episode_return = 0.0;
  int episode_length = 0;
  for (int step = 0; step < c.epoch_length; ++step) {
    if (step > 0 && step % c.mbpo.retrain_every == 0) fit_s += refit_and_roll_out(s, horizon, streams);
    const auto a = envs::to_action(s.agent.act(envs::obs_row(o), agents::ActMode::stochastic, streams.gen));
    const auto r = s.env->step(a);
    push_env_pool(s, o, a, r);
    ++s.progress.env_steps;
    bar.advance();
    episode_return += r.reward;
    ++episode_length;
    if (s.replay.size() > c.mbpo.min_pool)
      for (int u = 0; u < c.mbpo.updates_per_step; ++u) {
        if (epoch_updates > c.mbpo.update_throttle * s.progress.env_steps) break;
        s.agent.update(agents::mixed_batch(s.replay, *s.model_pool, c.sac.batch, c.mbpo.real_ratio, streams.rng),
                       streams.gen);
        ++epoch_updates;
        ++s.progress.sac_updates;
      }
    if (r.terminated || r.truncated) {
      s.metrics.add(s.progress.env_steps, "train", "episode_return", episode_return);
      s.metrics.add(s.progress.env_steps, "train", "episode_length", episode_length);
      ++s.progress.episodes;
      progress::set_field("env_steps", static_cast<double>(s.progress.env_steps));
      episode_return = 0.0;
      episode_length = 0;
      o = s.env->reset();
    } else {
      o = r.obs;
    }
  }
  s.metrics.add(s.progress.env_steps, "train", "sac_updates", static_cast<double>(s.progress.sac_updates));
  s.metrics.add(s.progress.env_steps, "mbpo", "rollout_horizon", horizon);
  return fit_s;
}

double evaluate(RunState& s, int epoch) {
  const auto st = s.config.mbpo_method() ? nn::Standardizer::identity(s.spec.obs_dim, s.spec.act_dim)
                                         : s.stats.snapshot(s.spec.act_dim);
  const std::uint64_t base = Rng::derive_seed(s.seed, "eval." + std::to_string(epoch));
  const auto& fit = s.config.fit;
  const auto e = agents::evaluate_batched(
      [&](const at::Tensor& obs) { return s.agent.act(st.obs_to_model(obs), agents::ActMode::deterministic); },
      [&](int k) { return envs::make_env(fit.env, fit.env_options, Rng::derive_seed(base, std::to_string(k))); },
      s.config.eval_episodes, 0, 1000, epoch_label(s, epoch) + " evaluation");
  for (std::size_t k = 0; k < e.returns.size(); ++k)
    s.eval_rows.push_back(csv_cells(s.progress.env_steps, k, e.returns[k], e.lengths[k], s.seed));
  s.metrics.add(s.progress.env_steps, "eval", "mean_return", e.mean_return);
  s.metrics.add(s.progress.env_steps, "eval", "std_return", e.std_return);
  progress::set_field("last_eval_return", e.mean_return);
  progress::set_field("last_eval_env_steps", static_cast<double>(s.progress.env_steps));
  return e.mean_return;
}

void write_predictions(RunState& s, const RunDir& dir, at::Generator& gen) {
  const auto val = s.model_val.all();
  if (val.size() == 0) return;
  const auto n = std::min<std::int64_t>(200, val.size());
  const auto st = s.stats.snapshot(s.spec.act_dim);
  const auto real = st.obs_to_model(val.obs.slice(0, 0, n));  // [n, T, S]
  at::Tensor pred;
  {
    torch::NoGradGuard no_grad;
    pred = s.models->model().rollout(real.select(1, 0), val.actions.slice(0, 0, n), real.size(1), gen);
  }
  const int T = static_cast<int>(real.size(1)), S = s.spec.obs_dim;
  std::string text = "source,window,fraction,t,energy_distance";
  for (int j = 0; j < S; ++j) text += ",obs_" + std::to_string(j);
  text += "\n";
  for (double fraction : {0.2, 0.6, 1.0}) {
    const int t = static_cast<int>(std::lround(fraction * (T - 1)));
    const auto r = real.select(1, t).contiguous(), p = pred.select(1, t).contiguous();
    const double energy = energy_distance(p, r);
    s.metrics.add(s.progress.env_steps, "prediction", "energy_distance_" + format_double(fraction), energy);
    for (const auto& [source, x] : {std::pair<const char*, at::Tensor>{"real", r}, {"model", p}})
      for (std::int64_t w = 0; w < n; ++w) {
        std::vector<float> values;
        for (int j = 0; j < S; ++j) values.push_back(x[w][j].item<float>());
        text += csv_row(source, w, fraction, t, energy, values);
      }
  }
  write_file_atomic(dir.file("predictions.csv"), text);
}

void finish_epoch(RunState& s, const RunDir& dir, int epoch, Clock::time_point start, double model_s,
                  double mean_return) {
  const double epoch_s = seconds_since(start);
  const auto at = s.progress.env_steps;
  s.metrics.add(at, "time", "epoch_seconds", epoch_s);
  s.metrics.add(at, "time", "model_seconds", model_s);
  s.metrics.add(at, "time", "seconds_per_1000_steps", 1000.0 * (epoch_s - model_s) / s.config.epoch_length);
  // Peak resident memory of the process so far (since it started: a resumed run counts afresh).
  s.metrics.add(at, "time", "peak_rss_mib", peak_rss_mib());
  logger()->info("epoch {}/{}: {} env steps, eval return {:.1f} ({:.0f} s, of which model training {:.0f} s)",
                 epoch + 1, s.config.epochs, at, mean_return, epoch_s, model_s);
  s.progress.epochs_done = epoch + 1;
  save_checkpoint(s, dir);
  progress::set_field("env_steps", static_cast<double>(at));
  progress::unit_done(s.progress.epochs_done);
}

}  // namespace ndrl::loop
