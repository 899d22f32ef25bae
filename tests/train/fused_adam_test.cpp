// The one-pass Adam against torch::optim::Adam::step: the same parameters, moments and step count
// after several steps (to float rounding), on tensors whose sizes leave a vector tail; the same
// state for a checkpoint; and Adam::step itself where the kernel does not apply.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <memory>
#include <sstream>
#include <vector>

#include "ndrl/core/error.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/fused_adam.hpp"

namespace ndrl::train {
namespace {

// Parameters of sizes 1, 15, 16, 37 and 7 x 33 x 5 (none but 16 a multiple of the vector width).
std::vector<at::Tensor> make_params(std::uint64_t seed) {
  auto gen = nn::make_generator(seed);
  std::vector<at::Tensor> params;
  for (const std::vector<std::int64_t>& shape : std::vector<std::vector<std::int64_t>>{{1}, {15}, {16}, {37}, {7, 33, 5}})
    params.push_back(torch::randn(shape, gen).requires_grad_(true));
  return params;
}

std::vector<at::Tensor> clone_params(const std::vector<at::Tensor>& params) {
  std::vector<at::Tensor> out;
  for (const auto& p : params) out.push_back(p.detach().clone().requires_grad_(true));
  return out;
}

// The same gradients on both sets at step `step`: a fixed draw per step, of varied scale.
void set_gradients(std::vector<at::Tensor>& a, std::vector<at::Tensor>& b, int step) {
  auto gen = nn::make_generator(100 + static_cast<std::uint64_t>(step));
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto g = torch::randn(a[i].sizes(), gen) * std::pow(10.0, static_cast<double>(i % 3) - 2.0);
    a[i].mutable_grad() = g.clone();
    b[i].mutable_grad() = g.clone();
  }
}

const torch::optim::AdamParamState& state_of(torch::optim::Adam& opt, const at::Tensor& p) {
  return static_cast<const torch::optim::AdamParamState&>(
      *opt.state().at(c10::guts::to_string(p.unsafeGetTensorImpl())));
}

void expect_close(const at::Tensor& fused, const at::Tensor& reference, double rtol, double atol, const char* what) {
  const double err = (fused - reference).abs().max().item<double>();
  const double tol = atol + rtol * reference.abs().max().item<double>();
  EXPECT_LE(err, tol) << what;
}

// Copies of the same parameters, one stepped by fused_adam_step and one by Adam::step, `steps`
// times with the same gradients.
struct SteppedPair {
  std::vector<at::Tensor> fused_params, ref_params;
  std::unique_ptr<torch::optim::Adam> fused, reference;
  SteppedPair(std::uint64_t seed, const torch::optim::AdamOptions& options, int steps)
      : fused_params(make_params(seed)), ref_params(clone_params(fused_params)) {
    fused = std::make_unique<torch::optim::Adam>(fused_params, options);
    reference = std::make_unique<torch::optim::Adam>(ref_params, options);
    for (int step = 0; step < steps; ++step) {
      set_gradients(fused_params, ref_params, step);
      fused_adam_step(*fused);
      reference->step();
    }
  }
};

void matches_adam(double weight_decay) {
  if (!fused_adam_supported()) GTEST_SKIP() << "no AVX-512F: fused_adam_step is Adam::step itself";
  SteppedPair run(1, torch::optim::AdamOptions(3e-3).weight_decay(weight_decay), 25);
  auto& fused_params = run.fused_params;
  auto& ref_params = run.ref_params;
  auto& fused = *run.fused;
  auto& reference = *run.reference;
  for (std::size_t i = 0; i < fused_params.size(); ++i) {
    // 25 steps of at most lr each moved every parameter by far more than the tolerance; the two
    // agree to a few float roundings.
    EXPECT_GT((ref_params[i] - make_params(1)[i]).abs().max().item<double>(), 1e-4);
    expect_close(fused_params[i], ref_params[i], 0.0, 1e-6, "parameter");
    const auto& fs = state_of(fused, fused_params[i]);
    const auto& rs = state_of(reference, ref_params[i]);
    EXPECT_EQ(fs.step(), 25);
    EXPECT_EQ(fs.step(), rs.step());
    expect_close(fs.exp_avg(), rs.exp_avg(), 1e-5, 0.0, "exp_avg");
    expect_close(fs.exp_avg_sq(), rs.exp_avg_sq(), 1e-5, 0.0, "exp_avg_sq");
  }
}

TEST(FusedAdam, MatchesTorchAdam) { matches_adam(0.0); }
TEST(FusedAdam, MatchesTorchAdamWithWeightDecay) { matches_adam(0.05); }

TEST(FusedAdam, ParamDecayIsAdamOnTheDecayedGradient) {
  // Parameters 1 and 4 with their own penalties wd/2 ||p||^2: the same update as Adam::step
  // after grad += wd p, the others untouched by it; the returned sums are ||p||^2 before each
  // step. Checked on the kernel (AVX-512) and on Adam::step (amsgrad has no kernel).
  for (const bool amsgrad : {false, true}) {
    SCOPED_TRACE(amsgrad ? "amsgrad: Adam::step" : "kernel");
    if (!amsgrad && !fused_adam_supported()) continue;
    auto fused_params = make_params(6);
    auto ref_params = clone_params(fused_params);
    const auto options = torch::optim::AdamOptions(3e-3).amsgrad(amsgrad);
    torch::optim::Adam fused(fused_params, options), reference(ref_params, options);
    const std::vector<double> wd{0.0, 0.3, 0.0, 0.0, 0.02};
    for (int step = 0; step < 6; ++step) {
      set_gradients(fused_params, ref_params, step);
      std::vector<ParamDecay> decay{{fused_params[1], wd[1]}, {fused_params[4], wd[4]}};
      std::vector<double> expected_sq;
      for (const auto& d : decay) expected_sq.push_back(d.param.detach().to(at::kDouble).pow(2).sum().item<double>());
      for (std::size_t i = 0; i < ref_params.size(); ++i)
        ref_params[i].mutable_grad() = ref_params[i].grad() + wd[i] * ref_params[i].detach();
      const auto sum_sq = fused_adam_step(fused, decay);
      reference.step();
      ASSERT_EQ(sum_sq.size(), 2u);
      for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(sum_sq[i], expected_sq[i], 1e-9 * expected_sq[i]) << i;
    }
    for (std::size_t i = 0; i < fused_params.size(); ++i) expect_close(fused_params[i], ref_params[i], 0.0, 1e-6, "parameter");
  }
}

TEST(FusedAdam, ParamDecayOfAnotherTensorIsAnError) {
  auto params = make_params(7);
  torch::optim::Adam opt(params, torch::optim::AdamOptions(1e-2));
  auto stranger = torch::ones({3}).requires_grad_(true);
  stranger.mutable_grad() = torch::ones({3});
  for (auto& p : params) p.mutable_grad() = torch::ones_like(p);
  EXPECT_THROW(fused_adam_step(opt, {{stranger, 0.1}}), Error);
  EXPECT_TRUE(torch::equal(params[0], make_params(7)[0]));  // nothing stepped
}

TEST(FusedAdam, KernelFirstStepIsSignedLearningRate) {
  if (!fused_adam_supported()) GTEST_SKIP() << "no AVX-512F";
  // At step 1 with zero moments: m = (1 - b1) g, v = (1 - b2) g^2, and the bias corrections make
  // the update -lr g / (|g| + eps sqrt(1 - b2)) ~ -lr sign(g) for |g| >> eps.
  std::vector<float> p(19, 1.0f), g(19), m(19, 0.0f), v(19, 0.0f);
  for (int i = 0; i < 19; ++i) g[static_cast<std::size_t>(i)] = (i % 2 ? 1.0f : -1.0f) * static_cast<float>(i + 1);
  fused_adam_kernel(p.data(), g.data(), m.data(), v.data(), 19, 1, torch::optim::AdamOptions(0.01));
  for (std::size_t i = 0; i < 19; ++i) {
    EXPECT_NEAR(p[i], 1.0f - 0.01f * (g[i] > 0 ? 1.0f : -1.0f), 1e-6) << i;
    EXPECT_NEAR(m[i], 0.1f * g[i], 1e-6f * std::abs(g[i])) << i;
    EXPECT_NEAR(v[i], 0.001f * g[i] * g[i], 1e-6f * g[i] * g[i]) << i;
  }
}

TEST(FusedAdam, SkipsParametersWithoutGradient) {
  auto params = make_params(2);
  const auto before = params[0].detach().clone();
  torch::optim::Adam opt(params, torch::optim::AdamOptions(1e-2));
  auto gen = nn::make_generator(3);
  for (std::size_t i = 1; i < params.size(); ++i) params[i].mutable_grad() = torch::randn(params[i].sizes(), gen);
  fused_adam_step(opt);
  EXPECT_TRUE(torch::equal(params[0], before));
  EXPECT_EQ(opt.state().count(c10::guts::to_string(params[0].unsafeGetTensorImpl())), 0u);
  EXPECT_EQ(state_of(opt, params[1]).step(), 1);
}

TEST(FusedAdam, SavedStateContinuesAsAdam) {
  // Three fused steps, the optimizer saved and loaded into a fresh one over copied parameters,
  // then two steps of Adam::step on each: the loaded one continues exactly where the first does.
  auto params = make_params(4);
  torch::optim::Adam opt(params, torch::optim::AdamOptions(1e-2));
  auto scratch = clone_params(params);
  for (int step = 0; step < 3; ++step) {
    set_gradients(params, scratch, step);
    fused_adam_step(opt);
  }
  std::stringstream buffer;
  {
    torch::serialize::OutputArchive archive;
    opt.save(archive);
    archive.save_to(buffer);
  }
  auto copy = clone_params(params);
  torch::optim::Adam loaded(copy, torch::optim::AdamOptions(1e-2));
  {
    torch::serialize::InputArchive archive;
    archive.load_from(buffer);
    loaded.load(archive);
  }
  for (int step = 3; step < 5; ++step) {
    set_gradients(params, copy, step);
    opt.step();
    loaded.step();
  }
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_TRUE(torch::equal(params[i], copy[i])) << i;
    EXPECT_EQ(state_of(loaded, copy[i]).step(), 5);
  }
}

TEST(FusedAdam, AmsgradTakesAdamStep) {
  // The kernel has no amsgrad: the step is Adam::step's, bit for bit.
  SteppedPair run(5, torch::optim::AdamOptions(1e-2).amsgrad(true), 3);
  for (std::size_t i = 0; i < run.fused_params.size(); ++i)
    EXPECT_TRUE(torch::equal(run.fused_params[i], run.ref_params[i])) << i;
}

}  // namespace
}  // namespace ndrl::train
