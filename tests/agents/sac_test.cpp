#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>

#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/agents/sac_cartpole_loop.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::agents {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("ndrl_sac_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// A buffer of `n` random transitions (every 5th terminal).
ReplayBuffer random_buffer(std::int64_t n, int S, int A, std::uint64_t seed) {
  ReplayBuffer buffer(n, S, A);
  Rng rng(seed);
  for (std::int64_t i = 0; i < n; ++i) {
    std::vector<float> s(S), a(A), s2(S);
    for (auto& v : s) v = static_cast<float>(rng.normal());
    for (auto& v : a) v = static_cast<float>(rng.uniform(-1.0, 1.0));
    for (auto& v : s2) v = static_cast<float>(rng.normal());
    buffer.push(s, a, rng.normal(), s2, i % 5 == 4);
  }
  return buffer;
}

// Test inputs from their own seeded generator (never LibTorch's global one).
at::Tensor normals(std::vector<std::int64_t> sizes, std::uint64_t seed) {
  auto gen = nn::make_generator(seed);
  return at::normal(0.0, 1.0, sizes, gen, torch::kFloat);
}
at::Tensor uniforms(std::vector<std::int64_t> sizes, std::uint64_t seed) {
  auto gen = nn::make_generator(seed);
  return at::rand(sizes, gen);
}

SacConfig tiny_config() {
  SacConfig c = SacConfig::cartpole();
  c.hidden = 8;
  c.batch = 6;
  c.tau = 0.1;
  c.buffer_capacity = 64;
  return c;
}

// ---- replay buffer --------------------------------------------------------------------------

TEST(ReplayBuffer, IsFifoAtCapacity) {
  ReplayBuffer buffer(5, 2, 1);
  for (int i = 0; i < 7; ++i) {
    const float v = static_cast<float>(i);
    buffer.push({v, -v}, {v / 10}, v, {v + 0.5f, -v}, i % 3 == 0);
  }
  EXPECT_EQ(buffer.size(), 5);
  // Positions 0 and 1 now hold transitions 5 and 6; 2..4 are the untouched 2..4.
  const auto all = buffer.rows({0, 1, 2, 3, 4});
  EXPECT_TRUE(torch::equal(all.reward.squeeze(1), torch::tensor({5.0f, 6.0f, 2.0f, 3.0f, 4.0f})));
  EXPECT_TRUE(torch::equal(all.mask.squeeze(1), torch::tensor({1.0f, 0.0f, 1.0f, 0.0f, 1.0f})));
  EXPECT_TRUE(torch::equal(all.obs.select(1, 1), -all.reward.squeeze(1)));
  EXPECT_TRUE(torch::equal(all.next_obs.select(1, 0), all.reward.squeeze(1) + 0.5f));
  EXPECT_TRUE(torch::allclose(all.action.squeeze(1), all.reward.squeeze(1) / 10));
  // A batch of the whole buffer is exactly the five newest transitions.
  Rng rng(3);
  for (int k = 0; k < 20; ++k) {
    const auto b = buffer.sample(5, rng).reward.squeeze(1).contiguous();
    const std::set<float> got(b.data_ptr<float>(), b.data_ptr<float>() + 5);
    EXPECT_EQ(got, (std::set<float>{2, 3, 4, 5, 6}));
  }
  EXPECT_THROW(buffer.sample(6, rng), Error);
  EXPECT_THROW(buffer.push({1.0f}, {0.0f}, 0.0, {1.0f, 2.0f}, false), Error);
}

TEST(ReplayBuffer, BatchesHaveNoDuplicateRowsAndCoverRowsUniformly) {
  ReplayBuffer buffer(100, 1, 1);
  for (int i = 0; i < 40; ++i) buffer.push({0.0f}, {0.0f}, i, {0.0f}, false);
  Rng rng(11);
  std::vector<int> counts(40, 0);
  const int draws = 2000;
  for (int k = 0; k < draws; ++k) {
    const auto r = buffer.sample(32, rng).reward.squeeze(1).contiguous();
    const std::set<float> rows(r.data_ptr<float>(), r.data_ptr<float>() + 32);
    ASSERT_EQ(rows.size(), 32u) << "batch " << k << " repeats a row";
    for (float v : rows) ++counts[static_cast<std::size_t>(v)];
  }
  // Each row is in a batch with probability 32/40: Binomial(2000, 0.8), sd 17.9; 5 sd.
  for (int i = 0; i < 40; ++i) EXPECT_NEAR(counts[i], 1600, 90) << "row " << i;
}

TEST(ReplayBuffer, CheckpointRoundTripSamplesAndOverwritesTheSame) {
  ReplayBuffer original = random_buffer(30, 3, 2, 5);
  for (int i = 0; i < 7; ++i) original.push({1, 2, 3}, {0.5f, -0.5f}, i, {3, 2, 1}, false);  // wrapped
  const auto path = temp_path("replay.pt");
  original.save(path);
  ReplayBuffer loaded(30, 3, 2);
  loaded.load(path);
  EXPECT_EQ(loaded.size(), 30);
  Rng r1(9), r2(9);
  const auto a = original.sample(16, r1), b = loaded.sample(16, r2);
  EXPECT_TRUE(torch::equal(a.obs, b.obs) && torch::equal(a.action, b.action) && torch::equal(a.reward, b.reward) &&
              torch::equal(a.next_obs, b.next_obs) && torch::equal(a.mask, b.mask));
  original.push({9, 9, 9}, {0, 0}, 99, {9, 9, 9}, true);
  loaded.push({9, 9, 9}, {0, 0}, 99, {9, 9, 9}, true);
  EXPECT_TRUE(torch::equal(original.rows({7}).reward, torch::full({1, 1}, 99.0f)));
  EXPECT_TRUE(torch::equal(loaded.rows({7}).reward, torch::full({1, 1}, 99.0f)));
  ReplayBuffer other_capacity(31, 3, 2);
  EXPECT_THROW(other_capacity.load(path), BadInput);
  fs::remove_all(path.parent_path());
}

// state() is the filled rows without a copy of them: its tensors are exactly those rows, and a
// checkpoint of it holds the same bytes as one of copies of them (rows(), an index_select), so
// the file is as before; in a buffer part full and in one that has wrapped.
TEST(ReplayBuffer, StateIsTheFilledRowsAndCheckpointsAsTheirCopyWould) {
  for (const int pushes : {12, 37}) {
    ReplayBuffer buffer(30, 3, 2);
    for (int i = 0; i < pushes; ++i) buffer.push({1.f * i, 2, 3}, {0.5f, -0.5f}, i, {3, 2, 1.f * i}, i % 5 == 0);
    ASSERT_EQ(buffer.size(), std::min(pushes, 30));
    std::vector<std::int64_t> all(static_cast<std::size_t>(buffer.size()));
    std::iota(all.begin(), all.end(), 0);
    const auto copies = buffer.rows(all);
    ReplayBuffer::State view = buffer.state();
    ReplayBuffer::State copy{copies.obs, copies.action, copies.reward, copies.next_obs, copies.mask, view.meta.clone()};
    EXPECT_TRUE(torch::equal(view.obs, copy.obs) && torch::equal(view.action, copy.action) &&
                torch::equal(view.reward, copy.reward) && torch::equal(view.next_obs, copy.next_obs) &&
                torch::equal(view.mask, copy.mask))
        << pushes << " pushes";
    nn::Checkpoint a, b;
    view.add_to(a, "pool");
    copy.add_to(b, "pool");
    EXPECT_EQ(a.to_bytes(), b.to_bytes()) << pushes << " pushes";
  }
}

// ---- configuration and sizes ----------------------------------------------------------------

TEST(SacConfig, PresetsAndValidation) {
  const auto c = SacConfig::cartpole();
  EXPECT_EQ(c.hidden, 200);
  EXPECT_EQ(c.batch, 32);
  EXPECT_DOUBLE_EQ(c.lr, 1e-3);
  EXPECT_DOUBLE_EQ(c.alpha, 0.3);
  EXPECT_EQ(c.buffer_capacity, 300000);
  EXPECT_FALSE(c.auto_alpha);
  const auto h = SacConfig::mujoco(envs::Family::hopper);
  EXPECT_EQ(h.hidden, 256);
  EXPECT_EQ(h.batch, 128);
  EXPECT_DOUBLE_EQ(h.lr, 3e-4);
  EXPECT_DOUBLE_EQ(h.alpha, 0.25);
  EXPECT_EQ(h.buffer_capacity, 1000000);
  EXPECT_DOUBLE_EQ(SacConfig::mujoco(envs::Family::walker2d).alpha, 0.25);
  EXPECT_DOUBLE_EQ(SacConfig::mujoco(envs::Family::swimmer).alpha, 0.2);
  EXPECT_THROW(SacConfig::mujoco(envs::Family::cartpole), BadInput);

  SacConfig read = SacConfig::cartpole();
  ConfigReader::read(YAML::Load("{hidden: 64, auto_alpha: true, tau: 0.01}"), "sac", read);
  EXPECT_EQ(read.hidden, 64);
  EXPECT_TRUE(read.auto_alpha);
  EXPECT_DOUBLE_EQ(read.tau, 0.01);
  EXPECT_THROW(ConfigReader::read(YAML::Load("{hiden: 64}"), "sac", read), BadInput);
  SacConfig bad = SacConfig::cartpole();
  bad.tau = 0.0;
  EXPECT_THROW(bad.validate("sac"), BadInput);
  bad = SacConfig::cartpole();
  bad.log_std_min = 3.0;
  EXPECT_THROW(bad.validate("sac"), BadInput);
}

TEST(Sac, MujocoPresetParameterCountsMatchTheSpec) {
  // mujoco-pipeline.md §3.7: SAC policy (256) and twin Q (256).
  struct Case {
    envs::Family family;
    int S, A;
    std::int64_t policy, twin_q;
  };
  for (const Case& c : {Case{envs::Family::swimmer, 10, 2, 69636, 138754},
                        Case{envs::Family::hopper, 12, 3, 70662, 140290},
                        Case{envs::Family::hopper, 10, 3, 70150, 139266},
                        Case{envs::Family::walker2d, 18, 6, 73740, 144898}}) {
    Sac sac({c.S, c.A}, SacConfig::mujoco(c.family), 0);
    EXPECT_EQ(nn::count_parameters(*sac.actor()), c.policy) << envs::family_name(c.family) << " S=" << c.S;
    EXPECT_EQ(nn::count_parameters(*sac.critic()), c.twin_q) << envs::family_name(c.family) << " S=" << c.S;
    EXPECT_EQ(nn::count_parameters(*sac.target_critic()), 0) << "the target is not trained";
    EXPECT_EQ(sac.target_critic()->parameters().size(), sac.critic()->parameters().size());
  }
}

TEST(Sac, DimsFromEnvBounds) {
  const auto env = envs::make_env("det-cartpole", 0);
  const auto d = SacDims::from_env(env->spec());
  EXPECT_EQ(d.obs_dim, 4);
  EXPECT_EQ(d.act_dim, 1);
  EXPECT_DOUBLE_EQ(d.action_scale, 1.0);
  EXPECT_DOUBLE_EQ(d.action_bias, 0.0);
  envs::EnvSpec box;
  box.obs_dim = 2;
  box.act_dim = 2;
  box.act_low = {0.0f, 0.0f};
  box.act_high = {4.0f, 4.0f};
  EXPECT_DOUBLE_EQ(SacDims::from_env(box).action_scale, 2.0);
  EXPECT_DOUBLE_EQ(SacDims::from_env(box).action_bias, 2.0);
  box.act_high = {4.0f, 3.0f};
  EXPECT_THROW(SacDims::from_env(box), BadInput);
}

// ---- the update against an independent computation ------------------------------------------

// Everything below in double, from the weights, written out.
using torch::indexing::Slice;

at::Tensor d(const at::Tensor& t) { return t.detach().to(torch::kDouble); }

struct ActorOut {
  at::Tensor mean, log_std;
};
ActorOut actor_by_hand(SacActor& actor, const at::Tensor& obs, double lo, double hi) {
  auto& layers = actor->trunk()->layers();
  auto h = d(obs);
  for (auto& l : layers) h = torch::relu(h.matmul(d(l->weight).t()) + d(l->bias));
  return {h.matmul(d(actor->mean_head()->weight).t()) + d(actor->mean_head()->bias),
          torch::clamp(h.matmul(d(actor->log_std_head()->weight).t()) + d(actor->log_std_head()->bias), lo, hi)};
}

at::Tensor q_by_hand(TwinQ& q, int k, const at::Tensor& obs, const at::Tensor& act) {
  auto h = torch::cat({d(obs), d(act)}, 1);
  for (std::size_t l = 0; l < 3; ++l) {
    h = h.matmul(d(q->weights()[l][k])) + d(q->biases()[l][k]);
    if (l < 2) h = torch::relu(h);
  }
  return h;  // [B, 1]
}

struct SampleByHand {
  at::Tensor action, log_prob;
};
// u = mean + std eps; a = tanh(u) scale + bias;
// log pi = sum_j [-(u - mean)^2 / (2 std^2) - log std - log(2 pi) / 2 - log(scale (1 - tanh^2 u) + 1e-6)].
SampleByHand sample_by_hand(const ActorOut& o, const at::Tensor& eps, double scale, double bias) {
  const auto u = o.mean + o.log_std.exp() * d(eps);
  const auto t = torch::tanh(u);
  const auto normal = -0.5 * ((u - o.mean) / o.log_std.exp()).square() - o.log_std - 0.5 * std::log(2 * M_PI);
  return {t * scale + bias, (normal - torch::log(scale * (1 - t.square()) + 1e-6)).sum(1, true)};
}

// In inference (the planner's terminal values) the twin critic runs as two fused three-layer
// chains: each Q and min(Q1, Q2) equal the networks written out in double, at the planner's
// K = 1700, at one row, and on an expanded (stride-0) observation.
TEST(Sac, CriticInInferenceEqualsTheNetworksWrittenOut) {
  const int S = 12, A = 3;
  Sac sac(SacDims{S, A, 1.0, 0.0}, SacConfig::mujoco(envs::Family::hopper), 7);
  auto gen = nn::make_generator(8);
  c10::InferenceMode inference;
  for (const std::int64_t batch : {std::int64_t{1700}, std::int64_t{1}}) {
    SCOPED_TRACE(batch);
    const auto obs = at::normal(0.0, 1.0, {batch, S}, gen), act = at::rand({batch, A}, gen) * 2 - 1;
    if (nn::fused_inference_enabled()) EXPECT_TRUE(nn::runs_fused(obs));
    const auto q = sac.critic()->forward(obs, act);  // [2, B, 1]
    const auto q1 = q_by_hand(sac.critic(), 0, obs, act), q2 = q_by_hand(sac.critic(), 1, obs, act);
    EXPECT_TRUE(torch::allclose(d(q[0]), q1, 1e-4, 1e-4));
    EXPECT_TRUE(torch::allclose(d(q[1]), q2, 1e-4, 1e-4));
    EXPECT_TRUE(torch::allclose(d(sac.q_min(obs, act)), torch::min(q1, q2), 1e-4, 1e-4));
    // The test can fail: the two networks differ.
    EXPECT_FALSE(torch::allclose(q1, q2, 1e-3, 1e-3));
  }
  const auto one = at::normal(0.0, 1.0, {1, S}, gen), acts = at::rand({64, A}, gen) * 2 - 1;
  const auto expanded = one.expand({64, S});
  EXPECT_TRUE(torch::allclose(d(sac.q_min(expanded, acts)),
                              torch::min(q_by_hand(sac.critic(), 0, expanded.contiguous(), acts),
                                         q_by_hand(sac.critic(), 1, expanded.contiguous(), acts)),
                              1e-4, 1e-4));
}

TEST(Sac, UpdateEqualsAnIndependentComputationOfTargetsAndLosses) {
  const int S = 3, A = 2;
  const SacDims dims{S, A, 2.0, 0.5};  // actions in (-1.5, 2.5): the affine map is exercised
  SacConfig config = tiny_config();
  Sac sac(dims, config, 42), before(dims, config, 42);  // `before` keeps the pre-update weights
  for (std::size_t l = 0; l < 3; ++l)  // hard copy at construction
    ASSERT_TRUE(torch::equal(before.target_critic()->weights()[l], before.critic()->weights()[l]));

  const auto buffer = random_buffer(20, S, A, 1);
  // A few identical updates first, so that the target critic differs from the online one.
  for (auto* agent : {&sac, &before}) {
    Rng warm_rng(2);
    auto warm_gen = nn::make_generator(3);
    for (int i = 0; i < 3; ++i) agent->update(buffer.sample(config.batch, warm_rng), warm_gen);
  }
  ASSERT_TRUE(torch::equal(sac.critic()->weights()[1], before.critic()->weights()[1]));
  ASSERT_FALSE(torch::equal(before.target_critic()->weights()[1], before.critic()->weights()[1]));
  Rng rng(4);
  const auto batch = buffer.sample(config.batch, rng);
  ASSERT_GT((batch.mask == 0).sum().item<int>(), 0) << "the batch should hold a terminal transition";
  auto gen = nn::make_generator(7);
  auto replay = gen.clone();
  const auto losses = sac.update(batch, gen);

  const double alpha = config.alpha, gamma = config.gamma;
  // Critic target with a' ~ pi(s') from the first [B, A] normals.
  const auto eps_next = at::normal(0.0, 1.0, {config.batch, A}, replay, torch::kFloat);
  const auto next = sample_by_hand(actor_by_hand(before.actor(), batch.next_obs, -20, 2), eps_next, 2.0, 0.5);
  const auto q_next = torch::min(q_by_hand(before.target_critic(), 0, batch.next_obs, next.action),
                                 q_by_hand(before.target_critic(), 1, batch.next_obs, next.action));
  const auto y = d(batch.reward) + d(batch.mask) * gamma * (q_next - alpha * next.log_prob);
  const double q1_loss = (q_by_hand(before.critic(), 0, batch.obs, batch.action) - y).square().mean().item<double>();
  const double q2_loss = (q_by_hand(before.critic(), 1, batch.obs, batch.action) - y).square().mean().item<double>();
  EXPECT_NEAR(losses.q1_loss, q1_loss, 1e-5 * (1 + q1_loss));
  EXPECT_NEAR(losses.q2_loss, q2_loss, 1e-5 * (1 + q2_loss));
  EXPECT_NEAR(losses.critic_loss, q1_loss + q2_loss, 1e-5 * (1 + q1_loss + q2_loss));
  EXPECT_DOUBLE_EQ(losses.alpha, 0.3);

  // Actor loss with a~ ~ pi(s) from the next normals, pre-update actor, just-updated critics.
  const auto eps_pi = at::normal(0.0, 1.0, {config.batch, A}, replay, torch::kFloat);
  const auto pi = sample_by_hand(actor_by_hand(before.actor(), batch.obs, -20, 2), eps_pi, 2.0, 0.5);
  const auto q_pi = torch::min(q_by_hand(sac.critic(), 0, batch.obs, pi.action), q_by_hand(sac.critic(), 1, batch.obs, pi.action));
  const double actor_loss = (alpha * pi.log_prob - q_pi).mean().item<double>();
  EXPECT_NEAR(losses.actor_loss, actor_loss, 1e-5 * (1 + std::abs(actor_loss)));
  EXPECT_NEAR(losses.entropy, -pi.log_prob.mean().item<double>(), 1e-5);
  // The critics and the actor did move.
  EXPECT_FALSE(torch::equal(sac.critic()->weights()[1], before.critic()->weights()[1]));
  EXPECT_FALSE(torch::equal(sac.actor()->mean_head()->weight, before.actor()->mean_head()->weight));

  // Soft update: theta' = (1 - tau) theta'_old + tau theta_new, bit for bit.
  const double tau = config.tau;
  const auto target = sac.target_critic()->parameters(), online = sac.critic()->parameters(),
             old_target = before.target_critic()->parameters();
  for (std::size_t i = 0; i < target.size(); ++i)
    EXPECT_TRUE(torch::equal(target[i], old_target[i] * (1 - tau) + online[i] * tau)) << "parameter " << i;
}

TEST(Sac, TerminalTransitionsBackUpTheRewardAlone) {
  // Every critic weight 0 and the output bias 0.7: Q = 0.7 everywhere. With mask 0 the target is
  // y = r, so each twin's loss is mean((0.7 - r)^2) = (0.3^2 + 0.7^2 + 1.7^2 + 1.3^2) / 4 = 1.29.
  SacConfig config = tiny_config();
  config.batch = 4;
  Sac sac({2, 1}, config, 1);
  {
    torch::NoGradGuard no_grad;
    for (auto* q : {&sac.critic(), &sac.target_critic()}) {
      for (auto& w : (*q)->weights()) w.zero_();
      (*q)->biases()[2].fill_(0.7);
    }
  }
  ReplayBatch b{normals({4, 2}, 1), uniforms({4, 1}, 2), torch::tensor({1.0f, 0.0f, -1.0f, 2.0f}).unsqueeze(1),
                normals({4, 2}, 3), torch::zeros({4, 1})};
  auto gen = nn::make_generator(3);
  const auto l = sac.update(b, gen);
  EXPECT_NEAR(l.q1_loss, 1.29, 1e-6);
  EXPECT_NEAR(l.q2_loss, 1.29, 1e-6);
  // A non-terminal copy backs up gamma (0.7 - alpha log pi'): a different loss.
  Sac again({2, 1}, config, 1);
  {
    torch::NoGradGuard no_grad;
    for (auto* q : {&again.critic(), &again.target_critic()}) {
      for (auto& w : (*q)->weights()) w.zero_();
      (*q)->biases()[2].fill_(0.7);
    }
  }
  b.mask = torch::ones({4, 1});
  auto gen2 = nn::make_generator(3);
  EXPECT_GT(std::abs(again.update(b, gen2).q1_loss - 1.29), 0.01);
}

// ---- the policy -----------------------------------------------------------------------------

TEST(Sac, DeterministicActionIsTanhOfTheMeanAndDrawsNothing) {
  const SacDims dims{4, 2, 3.0, -1.0};
  Sac sac(dims, tiny_config(), 5);
  const auto obs = normals({9, 4}, 1) * 3;
  auto gen = nn::make_generator(8);
  auto untouched = gen.clone();
  const auto a = sac.act(obs, ActMode::deterministic, gen);
  const auto mean = sac.actor()->forward(obs).mean.detach();
  EXPECT_TRUE(torch::allclose(a, torch::tanh(mean) * 3.0 - 1.0, 1e-6, 1e-6));
  EXPECT_TRUE(torch::equal(at::normal(0.0, 1.0, {4}, gen, torch::kFloat), at::normal(0.0, 1.0, {4}, untouched, torch::kFloat)))
      << "a deterministic action must not draw from the generator";
  const auto s = sac.act(normals({500, 4}, 2), ActMode::stochastic, gen);
  EXPECT_EQ(s.sizes(), (std::vector<std::int64_t>{500, 2}));
  EXPECT_TRUE((s >= -4.0).all().item<bool>() && (s <= 2.0).all().item<bool>());  // tanh saturates in float32
  EXPECT_GT(s.std().item<double>(), 0.1);
  EXPECT_THROW(sac.act(obs, ActMode::stochastic), Error) << "never LibTorch's global generator";
  EXPECT_FALSE(sac.act(obs, ActMode::stochastic, gen).requires_grad());
  EXPECT_EQ(sac.q_min(obs, a).sizes(), (std::vector<std::int64_t>{9, 1}));
}

TEST(Sac, EntropyTermWidensANarrowPolicy) {
  // With Q = 0 (all critic weights and biases 0, r = 0, mask = 0: y = 0, zero critic gradients,
  // so Adam leaves the critics at 0) the actor loss is alpha * mean(log pi): minimising it must
  // raise the entropy of a policy that starts narrow (std e^-3).
  SacConfig config = tiny_config();
  config.alpha = 1.0;
  config.lr = 1e-2;
  config.batch = 16;
  Sac sac({3, 1}, config, 2);
  {
    torch::NoGradGuard no_grad;
    for (auto* q : {&sac.critic(), &sac.target_critic()}) {
      for (auto& w : (*q)->weights()) w.zero_();
      for (auto& b : (*q)->biases()) b.zero_();
    }
    sac.actor()->log_std_head()->weight.zero_();
    sac.actor()->log_std_head()->bias.fill_(-3.0);
  }
  const ReplayBatch b{normals({16, 3}, 1), uniforms({16, 1}, 2), torch::zeros({16, 1}), normals({16, 3}, 3),
                      torch::zeros({16, 1})};
  auto gen = nn::make_generator(4);
  const double first = sac.update(b, gen).entropy;
  double last = first;
  for (int i = 0; i < 40; ++i) last = sac.update(b, gen).entropy;
  EXPECT_GT(last, first + 1.0) << "entropy " << first << " -> " << last;
  EXPECT_GT(sac.actor()->forward(b.obs).log_std.mean().item<double>(), -2.0);
  EXPECT_EQ(sac.critic()->weights()[2].abs().sum().item<double>(), 0.0) << "the critics should not have moved";
}

TEST(Sac, AutomaticTemperatureMovesAlphaTowardsTheTargetEntropy) {
  // A narrow policy has entropy far below -A: J(alpha) must raise alpha; a wide one lowers it.
  for (const double log_std : {-4.0, 0.0}) {
    SacConfig config = tiny_config();
    config.auto_alpha = true;
    config.alpha = 0.3;
    config.lr = 1e-2;
    Sac sac({3, 1}, config, 2);
    {
      torch::NoGradGuard no_grad;
      sac.actor()->log_std_head()->weight.zero_();
      sac.actor()->log_std_head()->bias.fill_(log_std);
      sac.actor()->mean_head()->weight.zero_();
    }
    EXPECT_NEAR(sac.alpha(), 0.3, 1e-6);
    const auto buffer = random_buffer(40, 3, 1, 3);
    Rng rng(1);
    auto gen = nn::make_generator(2);
    for (int i = 0; i < 5; ++i) sac.update(buffer.sample(config.batch, rng), gen);
    if (log_std < 0)
      EXPECT_GT(sac.alpha(), 0.3);
    else
      EXPECT_LT(sac.alpha(), 0.3);
  }
}

// ---- reproducibility and checkpoints --------------------------------------------------------

std::vector<SacLosses> run_updates(Sac& sac, const ReplayBuffer& buffer, int n, std::uint64_t seed) {
  Rng rng(seed);
  auto gen = nn::make_generator(seed);
  std::vector<SacLosses> out;
  for (int i = 0; i < n; ++i) out.push_back(sac.update(buffer.sample(sac.config().batch, rng), gen));
  return out;
}

bool same(const SacLosses& a, const SacLosses& b) {
  return a.q1_loss == b.q1_loss && a.q2_loss == b.q2_loss && a.actor_loss == b.actor_loss &&
         a.entropy == b.entropy && a.alpha == b.alpha && a.alpha_loss == b.alpha_loss;
}

TEST(Sac, SameSeedsGiveIdenticalLossesAndOtherSeedsDoNot) {
  const auto buffer = random_buffer(200, 4, 1, 8);
  SacConfig config = SacConfig::cartpole();
  config.hidden = 32;
  Sac a({4, 1}, config, 1), b({4, 1}, config, 1), other_init({4, 1}, config, 2), other_noise({4, 1}, config, 1);
  const auto la = run_updates(a, buffer, 25, 3), lb = run_updates(b, buffer, 25, 3);
  const auto lc = run_updates(other_init, buffer, 25, 3), ld = run_updates(other_noise, buffer, 25, 4);
  for (int i = 0; i < 25; ++i) EXPECT_TRUE(same(la[i], lb[i])) << "update " << i;
  EXPECT_FALSE(same(la.back(), lc.back()));
  EXPECT_FALSE(same(la.back(), ld.back()));
  EXPECT_TRUE(torch::equal(a.actor()->mean_head()->weight, b.actor()->mean_head()->weight));
}

TEST(Sac, CheckpointRoundTripRestoresActionsValuesAndTheNextUpdate) {
  const auto buffer = random_buffer(200, 4, 2, 9);
  SacConfig config = SacConfig::cartpole();
  config.hidden = 32;
  config.auto_alpha = true;  // also covers log_alpha and its optimiser
  Sac trained({4, 2}, config, 1);
  run_updates(trained, buffer, 15, 5);
  const auto path = temp_path("sac.pt");
  trained.save(path);
  Sac loaded({4, 2}, config, 99);
  loaded.load(path);

  const auto obs = normals({7, 4}, 1);
  EXPECT_TRUE(torch::equal(trained.act(obs, ActMode::deterministic), loaded.act(obs, ActMode::deterministic)));
  auto g1 = nn::make_generator(6), g2 = nn::make_generator(6);
  const auto sa = trained.act(obs, ActMode::stochastic, g1);
  EXPECT_TRUE(torch::equal(sa, loaded.act(obs, ActMode::stochastic, g2)));
  EXPECT_TRUE(torch::equal(trained.q_min(obs, sa), loaded.q_min(obs, sa)));
  EXPECT_TRUE(torch::equal(trained.log_alpha(), loaded.log_alpha()));
  EXPECT_NE(trained.alpha(), 0.3) << "log_alpha should have been tuned";
  // The next updates agree: optimiser moments and step counts came back too.
  const auto next_a = run_updates(trained, buffer, 3, 7), next_b = run_updates(loaded, buffer, 3, 7);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same(next_a[i], next_b[i])) << "update " << i;
  const auto pa = trained.critic()->parameters(), pb = loaded.critic()->parameters();
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i]));
  const auto ta = trained.target_critic()->parameters(), tb = loaded.target_critic()->parameters();
  for (std::size_t i = 0; i < ta.size(); ++i) EXPECT_TRUE(torch::equal(ta[i], tb[i]));

  // A checkpoint of another shape, or a truncated file, is bad input.
  SacConfig wider = config;
  wider.hidden = 48;
  Sac mismatched({4, 2}, wider, 1);
  EXPECT_THROW(mismatched.load(path), BadInput);
  const auto bytes = fs::file_size(path);
  fs::resize_file(path, bytes / 2);
  EXPECT_THROW(loaded.load(path), BadInput);
  fs::remove_all(path.parent_path());
}

// ---- the CartPole loop ----------------------------------------------------------------------

TEST(SacCartPole, CountsEpisodesStepsAndUpdatesLikeTheReference) {
  auto env = envs::make_env("det-cartpole", 1), eval_env = envs::make_env("det-cartpole", 2);
  SacConfig config = SacConfig::cartpole();
  config.hidden = 16;
  config.batch = 4;
  Sac sac(SacDims::from_env(env->spec()), config, 0);
  SacCartPoleLoopConfig loop;
  loop.n_episodes = 3;  // episodes 0..3
  loop.max_episode_steps = 5;
  loop.monitor_every = 2;
  loop.monitor_episodes = 2;
  loop.final_eval_episodes = 3;
  MetricsLog log;
  const auto r = train_sac_cartpole(sac, *env, *eval_env, loop, &log);
  EXPECT_EQ(r.episodes, 4);
  EXPECT_EQ(r.env_steps, 20) << "random CartPole episodes last longer than 5 steps";
  EXPECT_EQ(r.updates, 20 - 5) << "an update at every step once the buffer holds more than `batch`";
  EXPECT_FALSE(r.budget_reached);
  int train = 0, monitor = 0, final_rows = 0;
  for (const auto& row : log.rows()) {
    train += row.phase == "train" && row.metric == "episode_return";
    monitor += row.phase == "monitor" && row.metric == "mean_return";
    final_rows += row.phase == "final";
  }
  EXPECT_EQ(train, 4);
  EXPECT_EQ(monitor, 2) << "after episodes 2 and 4";
  EXPECT_EQ(final_rows, 2);
  ASSERT_EQ(r.final_eval.returns.size(), 3u);
  EXPECT_EQ(log.last("final", "mean_return"), r.final_eval.mean_return);

  // The step budget ends the loop mid-episode.
  Sac fresh(SacDims::from_env(env->spec()), config, 0);
  loop.n_episodes = 100;
  loop.max_episode_steps = 500;
  loop.max_env_steps = 37;
  loop.monitor_every = 0;
  const auto b = train_sac_cartpole(fresh, *env, *eval_env, loop);
  EXPECT_TRUE(b.budget_reached);
  EXPECT_EQ(b.env_steps, 37);
  EXPECT_EQ(b.updates, 37 - 5);
}

TEST(SacCartPole, EvaluationStatisticsArePopulationMoments) {
  auto env = envs::make_env("det-cartpole", 3);
  Sac sac(SacDims::from_env(env->spec()), tiny_config(), 0);
  const auto e = evaluate_policy(sac, *env, 6);
  ASSERT_EQ(e.returns.size(), 6u);
  double m = 0;
  for (double v : e.returns) m += v / 6;
  double var = 0;
  for (double v : e.returns) var += (v - m) * (v - m) / 6;
  EXPECT_NEAR(e.mean_return, m, 1e-9);
  EXPECT_NEAR(e.std_return, std::sqrt(var), 1e-9);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(e.returns[i], e.lengths[i]) << "CartPole's return is its length";
}

TEST(SacCartPole, SolvesDeterministicCartPole) {
  // The §7.2 preset on det-cartpole, budgeted in env steps; 10 deterministic evaluation episodes
  // in a separately seeded env must average >= 475 (the maximum is 500). With these seeds the
  // deterministic policy first holds 500 at ~24.6k steps (monitoring every 3 episodes: >= 482
  // from 24.6k to 33k; budgets of 26k, 28k and 30k all pass). Other seeds took 23k-31k steps, so
  // a change that alters the trajectory (even float rounding) may need a budget of ~35k.
  constexpr std::int64_t kBudget = 26000;
  auto env = envs::make_env("det-cartpole", 1), eval_env = envs::make_env("det-cartpole", 2);
  Sac sac(SacDims::from_env(env->spec()), SacConfig::cartpole(), 0);
  SacCartPoleLoopConfig loop;
  loop.max_env_steps = kBudget;
  loop.monitor_every = 0;
  loop.final_eval_episodes = 10;
  loop.seed = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto r = train_sac_cartpole(sac, *env, *eval_env, loop);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("SAC det-cartpole: %lld env steps, %d episodes, %lld updates, %.1f s, eval mean %.1f (std %.1f)\n",
              static_cast<long long>(r.env_steps), r.episodes, static_cast<long long>(r.updates), seconds,
              r.final_eval.mean_return, r.final_eval.std_return);
  EXPECT_GE(r.final_eval.mean_return, 475.0);
}

}  // namespace
}  // namespace ndrl::agents
