#include "ndrl/agents/batch_evaluation.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <vector>

#include "ndrl/core/config.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/envs/env.hpp"

namespace ndrl::agents {

PolicyEvaluation evaluate_batched(const BatchPolicy& policy, const EpisodeEnvFactory& make_env, int episodes,
                                  int max_steps, int chunk, const std::string& label) {
  require(episodes >= 0, "episodes", episodes, "must be >= 0");
  require(chunk >= 0, "chunk", chunk, "must be >= 0 (0 = all at once)");
  PolicyEvaluation e;
  e.returns.assign(static_cast<std::size_t>(episodes), 0.0);
  e.lengths.assign(static_cast<std::size_t>(episodes), 0);
  const int per_chunk = chunk == 0 ? std::max(episodes, 1) : chunk;
  torch::NoGradGuard no_grad;
  progress::Phase bar(label, episodes, "episodes");
  int finished = 0;
  for (int begin = 0; begin < episodes; begin += per_chunk) {
    const int end = std::min(episodes, begin + per_chunk);
    std::vector<std::unique_ptr<envs::Env>> envs;
    std::vector<envs::Obs> obs;
    std::vector<int> running;  // episode indices still going
    for (int i = begin; i < end; ++i) {
      envs.push_back(make_env(i));
      obs.push_back(envs.back()->reset());
      running.push_back(i);
    }
    const auto& spec = envs.front()->spec();
    const int S = spec.obs_dim, A = spec.act_dim;
    while (!running.empty()) {
      auto batch = torch::empty({static_cast<std::int64_t>(running.size()), S});  // [B, S]
      float* rows = batch.data_ptr<float>();
      for (std::size_t b = 0; b < running.size(); ++b)
        std::copy(obs[running[b] - begin].begin(), obs[running[b] - begin].end(), rows + b * S);
      const auto actions = policy(batch).to(torch::kFloat).contiguous();  // [B, A]
      const float* act = actions.data_ptr<float>();
      std::vector<int> still;
      for (std::size_t b = 0; b < running.size(); ++b) {
        const int i = running[b];
        envs::Action a(act + b * A, act + (b + 1) * A);
        for (int j = 0; j < A; ++j) a[j] = std::clamp(a[j], spec.act_low[j], spec.act_high[j]);
        const auto r = envs[i - begin]->step(a);
        e.returns[i] += r.reward;
        ++e.lengths[i];
        obs[i - begin] = r.obs;
        const bool capped = max_steps > 0 && e.lengths[i] >= max_steps;
        if (!(r.terminated || r.truncated || capped))
          still.push_back(i);
        else
          ++finished;
      }
      bar.update(finished);
      running.swap(still);
    }
  }
  summarise(e);
  return e;
}

BatchPolicy deterministic_policy(Sac& agent) {
  return [&agent](const at::Tensor& obs) { return agent.act(obs, ActMode::deterministic); };
}

}  // namespace ndrl::agents
