#include "ndrl/train/windows.hpp"

#include <torch/torch.h>

namespace ndrl::train {

WindowSet WindowSet::index(const at::Tensor& rows) const { return {obs.index_select(0, rows), actions.index_select(0, rows)}; }

WindowSet WindowSet::slice(std::int64_t begin, std::int64_t end) const {
  return {obs.slice(0, begin, end), actions.slice(0, begin, end)};
}

nn::Standardizer window_standardizer(const WindowSet& w) {
  const int S = static_cast<int>(w.obs.size(2)), A = static_cast<int>(w.actions.size(2));
  return nn::Standardizer::fit(torch::cat({w.obs, w.actions}, 2).reshape({-1, S + A}), S, /*unbiased=*/true);
}

WindowSet to_model(const WindowSet& w, const nn::Standardizer& s) {
  if (w.size() == 0) return w;
  return {s.obs_to_model(w.obs), s.act_to_model(w.actions)};
}

WindowSet collect_random_windows(envs::Env& env, int n, int length, Rng& rng) {
  const auto& spec = env.spec();
  const int S = spec.obs_dim, A = spec.act_dim;
  auto obs = torch::empty({n, length, S});
  auto act = torch::empty({n, length, A});
  auto obs_a = obs.accessor<float, 3>();
  auto act_a = act.accessor<float, 3>();
  std::vector<envs::Obs> states;
  std::vector<envs::Action> actions;
  for (int w = 0; w < n;) {
    states.assign(1, env.reset());
    actions.clear();
    while (true) {
      const envs::Action a = envs::uniform_action(spec, rng);
      const auto r = env.step(a);
      actions.push_back(a);
      states.push_back(r.obs);
      if (r.terminated || r.truncated) break;
    }
    actions.emplace_back(static_cast<std::size_t>(A), 0.0f);  // the zero padding action
    const int n_states = static_cast<int>(states.size());
    if (n_states < length) continue;
    const int start = n_states == length ? 0 : static_cast<int>(rng.below(static_cast<std::uint64_t>(n_states - length)));
    for (int t = 0; t < length; ++t) {
      const auto& s = states[static_cast<std::size_t>(start + t)];
      const auto& a = actions[static_cast<std::size_t>(start + t)];
      for (int j = 0; j < S; ++j) obs_a[w][t][j] = s[static_cast<std::size_t>(j)];
      for (int j = 0; j < A; ++j) act_a[w][t][j] = a[static_cast<std::size_t>(j)];
    }
    ++w;
  }
  return {obs, act};
}

Transitions collect_random_transitions(envs::Env& env, int n, Rng& rng) {
  const auto& spec = env.spec();
  const int S = spec.obs_dim, A = spec.act_dim;
  Transitions t{torch::empty({n, S}), torch::empty({n, A}), torch::empty({n}), torch::empty({n, S})};
  auto obs_a = t.obs.accessor<float, 2>(), act_a = t.actions.accessor<float, 2>(), next_a = t.next_obs.accessor<float, 2>();
  auto rew_a = t.rewards.accessor<float, 1>();
  envs::Obs obs = env.reset();
  for (int i = 0; i < n; ++i) {
    const envs::Action a = envs::uniform_action(spec, rng);
    for (int j = 0; j < A; ++j) act_a[i][j] = a[static_cast<std::size_t>(j)];
    const auto r = env.step(a);
    for (int j = 0; j < S; ++j) {
      obs_a[i][j] = obs[static_cast<std::size_t>(j)];
      next_a[i][j] = r.obs[static_cast<std::size_t>(j)];
    }
    rew_a[i] = static_cast<float>(r.reward);
    obs = (r.terminated || r.truncated) ? env.reset() : r.obs;
  }
  return t;
}

std::vector<std::pair<std::vector<envs::Obs>, std::vector<envs::Action>>> cut_episode(const Episode& ep, int T,
                                                                                     bool* has_tail) {
  std::vector<std::pair<std::vector<envs::Obs>, std::vector<envs::Action>>> windows;
  const int L = ep.length();
  *has_tail = false;
  for (int k = 0; (k + 1) * T <= L; ++k)
    windows.emplace_back(std::vector<envs::Obs>(ep.obs.begin() + k * T, ep.obs.begin() + (k + 1) * T),
                         std::vector<envs::Action>(ep.actions.begin() + k * T, ep.actions.begin() + (k + 1) * T));
  if (L % T != 0 && L >= T) {
    windows.emplace_back(std::vector<envs::Obs>(ep.obs.begin() + (L - T), ep.obs.begin() + L),
                         std::vector<envs::Action>(ep.actions.begin() + (L - T), ep.actions.begin() + L));
    *has_tail = true;
  }
  return windows;
}

WindowBuffer::WindowBuffer(int capacity, int length, int obs_dim, int act_dim)
    : capacity_(capacity), length_(length), obs_dim_(obs_dim), act_dim_(act_dim) {
  obs_ = torch::empty({capacity, length, obs_dim});
  actions_ = torch::empty({capacity, length, act_dim});
}

void WindowBuffer::push(const std::vector<envs::Obs>& obs, const std::vector<envs::Action>& actions) {
  auto o = obs_.accessor<float, 3>();
  auto a = actions_.accessor<float, 3>();
  for (int t = 0; t < length_; ++t) {
    for (int j = 0; j < obs_dim_; ++j) o[next_][t][j] = obs[static_cast<std::size_t>(t)][static_cast<std::size_t>(j)];
    for (int j = 0; j < act_dim_; ++j) a[next_][t][j] = actions[static_cast<std::size_t>(t)][static_cast<std::size_t>(j)];
  }
  next_ = (next_ + 1) % capacity_;
  size_ = std::min<std::int64_t>(size_ + 1, capacity_);
}

WindowSet WindowBuffer::all() const {
  if (size_ < capacity_) return {obs_.slice(0, 0, size_), actions_.slice(0, 0, size_)};
  // Full ring: oldest window is at next_.
  const auto order = torch::remainder(torch::arange(next_, next_ + capacity_, torch::kLong), capacity_);
  return {obs_.index_select(0, order), actions_.index_select(0, order)};
}

WindowSet WindowBuffer::sample(int batch, at::Generator& gen) const {
  const auto n = std::min<std::int64_t>(batch, size_);
  const auto rows = torch::randperm(size_, gen, torch::kLong).slice(0, 0, n);
  return {obs_.index_select(0, rows), actions_.index_select(0, rows)};
}

void store_episode(const Episode& ep, int T, double val_ratio, bool tail_to_train, WindowBuffer& train,
                   WindowBuffer& val, Rng& rng) {
  bool has_tail = false;
  const auto windows = cut_episode(ep, T, &has_tail);
  const bool to_val = rng.uniform() < val_ratio;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const bool is_tail = has_tail && i + 1 == windows.size();
    WindowBuffer& dest = (is_tail && tail_to_train) ? train : (to_val ? val : train);
    dest.push(windows[i].first, windows[i].second);
  }
}

}  // namespace ndrl::train
