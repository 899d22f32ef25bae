// Fused inference layers (nn/fused.hpp) against the same layers written out with LibTorch's own
// ops in float64: every activation, odd and degenerate widths, batch sizes from 1 up, strided
// inputs, repacking on a weight change and only then, and bf16 within bf16's rounding.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "ndrl/core/error.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/mlp.hpp"

namespace ndrl::nn {
namespace {

at::Tensor reference(const std::vector<DenseLayer>& layers, const at::Tensor& x) {
  auto h = x.to(torch::kDouble);
  for (const auto& l : layers) {
    h = torch::linear(h, l.weight.to(torch::kDouble), l.bias.to(torch::kDouble));
    switch (l.activation) {
      case Activation::none: break;
      case Activation::relu: h = torch::relu(h); break;
      case Activation::leaky_relu: h = torch::where(h > 0, h, 0.2 * h); break;
      case Activation::tanh: h = torch::tanh(h); break;
      case Activation::silu: h = h * torch::sigmoid(h); break;
    }
  }
  return h;
}

std::vector<DenseLayer> random_layers(const std::vector<std::int64_t>& widths, Activation hidden, Activation out,
                                      std::uint64_t seed) {
  auto gen = make_generator(seed);
  std::vector<DenseLayer> layers;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    const double scale = 1.0 / std::sqrt(static_cast<double>(widths[i]));
    layers.push_back({at::normal(0.0, scale, {widths[i + 1], widths[i]}, gen), at::normal(0.0, 0.5, {widths[i + 1]}, gen),
                      i + 2 < widths.size() ? hidden : out});
  }
  return layers;
}

// Largest |fused - reference| relative to the reference's largest magnitude.
double relative_error(const at::Tensor& got, const at::Tensor& want) {
  return (got.to(torch::kDouble) - want).abs().max().item<double>() / std::max(1e-12, want.abs().max().item<double>());
}

class Fused : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fused_inference_enabled()) GTEST_SKIP() << "fused layers are off on this backend (NDRL_GEMM/NDRL_FUSED)";
  }
};

TEST_F(Fused, EveryActivationAndShapeMatchesTheLayersWrittenOut) {
  const std::vector<Activation> activations{Activation::none, Activation::relu, Activation::leaky_relu,
                                            Activation::tanh, Activation::silu};
  const std::vector<std::vector<std::int64_t>> shapes{{12, 256, 256, 3}, {15, 100, 100, 100, 12}, {1, 1},
                                                      {7, 33, 1}, {128, 128}, {3, 17, 5, 64}};
  const std::vector<std::int64_t> batches{1, 2, 31, 1700};
  std::uint64_t seed = 10;
  for (const auto act : activations)
    for (const auto& widths : shapes) {
      const auto layers = random_layers(widths, act, act, ++seed);
      FusedMlp fused;
      for (const auto m : batches) {
        const auto x = at::normal(0.0, 1.0, {m, widths.front()}, make_generator(seed + 1000));
        const auto got = fused.forward(layers, x);
        ASSERT_EQ(got.sizes(), (std::vector<std::int64_t>{m, widths.back()}));
        ASSERT_EQ(got.scalar_type(), torch::kFloat);
        // float32 products of up to 256 terms: a few float32 ulps of the result's scale.
        EXPECT_LT(relative_error(got, reference(layers, x)), 2e-5)
            << activation_name(act) << " widths " << c10::str(widths) << " batch " << m;
      }
    }
}

// A rollout's batch shrinks every step and a holdout set ends in a new remainder every refit: each
// batch size has its plan, but all of them share one workspace, as large as the largest batch's,
// and a plan run after a larger or smaller one still computes its own rows (five hidden layers of
// different widths: the two alternating regions hold every depth).
TEST_F(Fused, ManyBatchSizesShareOneWorkspace) {
  const auto layers = random_layers({9, 64, 200, 48, 200, 32, 5}, Activation::silu, Activation::none, 21);
  FusedMlp largest_alone;
  const auto x_max = at::normal(0.0, 1.0, {1000, 9}, make_generator(22));
  largest_alone.forward(layers, x_max);
  const std::int64_t one_set = largest_alone.workspace_bytes();
  EXPECT_GE(one_set, 2 * 1000 * 200 * 4) << "two hidden regions of the widest layer at 1000 rows";
  EXPECT_LT(one_set, 2 * 1000 * 200 * 4 + (1 << 20));

  FusedMlp fused;
  std::uint64_t seed = 100;
  for (std::int64_t m = 1000; m > 960; --m) {  // 40 sizes, past the 32 plans kept
    const auto x = at::normal(0.0, 1.0, {m, 9}, make_generator(++seed));
    EXPECT_LT(relative_error(fused.forward(layers, x), reference(layers, x)), 2e-5) << "batch " << m;
  }
  EXPECT_EQ(fused.plans_built(), 40);
  EXPECT_EQ(fused.workspace_bytes(), one_set);
  for (const std::int64_t m : {7, 1000, 7, 500}) {
    const auto x = at::normal(0.0, 1.0, {m, 9}, make_generator(++seed));
    EXPECT_LT(relative_error(fused.forward(layers, x), reference(layers, x)), 2e-5) << "batch " << m;
  }
  EXPECT_EQ(fused.workspace_bytes(), one_set);
}

TEST_F(Fused, WeightsStoredInByOutGiveTheSameLayers) {
  const auto layers = random_layers({6, 30, 30, 5}, Activation::silu, Activation::none, 12);
  std::vector<DenseLayer> transposed;
  for (const auto& l : layers) transposed.push_back({l.weight.t().contiguous(), l.bias, l.activation, true});
  FusedMlp fused;
  const auto x = at::normal(0.0, 1.0, {40, 6}, make_generator(13));
  EXPECT_LT(relative_error(fused.forward(transposed, x), reference(layers, x)), 2e-5);
}

TEST_F(Fused, StridedInputsAndZeroRowsAreHandled) {
  const auto layers = random_layers({6, 40, 4}, Activation::relu, Activation::none, 3);
  FusedMlp fused;
  const auto wide = at::normal(0.0, 1.0, {50, 12}, make_generator(4));
  const auto x = wide.slice(1, 3, 9);  // [50, 6], row stride 12
  ASSERT_FALSE(x.is_contiguous());
  EXPECT_LT(relative_error(fused.forward(layers, x), reference(layers, x)), 2e-5);
  const auto xt = at::normal(0.0, 1.0, {6, 9}, make_generator(5)).t();  // [9, 6], column-major
  EXPECT_LT(relative_error(fused.forward(layers, xt), reference(layers, xt)), 2e-5);
  EXPECT_EQ(fused.forward(layers, at::zeros({0, 6})).sizes(), (std::vector<std::int64_t>{0, 4}));
}

TEST_F(Fused, RepacksOnEveryWeightChangeAndOnlyThen) {
  auto layers = random_layers({5, 20, 3}, Activation::tanh, Activation::none, 6);
  FusedMlp fused;
  const auto x = at::normal(0.0, 1.0, {8, 5}, make_generator(7));
  fused.forward(layers, x);
  fused.forward(layers, x);
  fused.forward(layers, at::normal(0.0, 1.0, {3, 5}, make_generator(8)));  // another batch size
  EXPECT_EQ(fused.packs(), 1);
  // An in-place change to one bias element (as an optimizer step makes, through .data()).
  layers[1].bias.data()[2] += 0.25;
  EXPECT_LT(relative_error(fused.forward(layers, x), reference(layers, x)), 2e-5);
  EXPECT_EQ(fused.packs(), 2);
  // Inside a scope the weights are trusted after the first check: a change there is not seen
  // until the next scope (the contract of InferenceScope).
  {
    InferenceScope scope;
    fused.forward(layers, x);
    layers[0].weight.data()[0][0] += 1.0;
    fused.forward(layers, x);
    EXPECT_EQ(fused.packs(), 2);
  }
  EXPECT_LT(relative_error(fused.forward(layers, x), reference(layers, x)), 2e-5);
  EXPECT_EQ(fused.packs(), 3);
}

// New values of the same shapes (an optimiser step) are repacked into the plans of every batch
// size at once, also when those were made inside an InferenceMode (a plan) and the new weights
// come outside it (a SAC update); new shapes start over.
TEST_F(Fused, NewWeightsReachEveryBatchSizeAcrossInferenceModes) {
  auto layers = random_layers({6, 40, 40, 2}, Activation::relu, Activation::none, 20);
  FusedMlp fused;
  const auto x8 = at::normal(0.0, 1.0, {8, 6}, make_generator(21)), x3 = at::normal(0.0, 1.0, {3, 6}, make_generator(22));
  {
    c10::InferenceMode inference;
    fused.forward(layers, x8);
    fused.forward(layers, x3);
  }
  EXPECT_EQ(fused.packs(), 1);
  const auto fresh = random_layers({6, 40, 40, 2}, Activation::relu, Activation::none, 23);
  {
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < layers.size(); ++i) {
      layers[i].weight.copy_(fresh[i].weight);
      layers[i].bias.copy_(fresh[i].bias);
    }
    EXPECT_LT(relative_error(fused.forward(layers, x8), reference(layers, x8)), 2e-5);
    EXPECT_LT(relative_error(fused.forward(layers, x3), reference(layers, x3)), 2e-5);
    EXPECT_EQ(fused.packs(), 2);
  }
  {
    c10::InferenceMode inference;
    EXPECT_LT(relative_error(fused.forward(layers, x3), reference(layers, x3)), 2e-5);
  }
  const auto wider = random_layers({6, 50, 2}, Activation::tanh, Activation::none, 24);
  EXPECT_LT(relative_error(fused.forward(wider, x8), reference(wider, x8)), 2e-5);
  EXPECT_EQ(fused.packs(), 3);
}

TEST_F(Fused, Bf16StaysWithinBf16RoundingAndOnlyInsideABf16Scope) {
  if (!cpu_runs_bf16()) GTEST_SKIP() << "no native bf16 on this CPU";
  const auto layers = random_layers({12, 256, 256, 3}, Activation::relu, Activation::none, 9);
  FusedMlp fused;
  const auto x = at::normal(0.0, 1.0, {1700, 12}, make_generator(10));
  const auto want = reference(layers, x);
  const double f32_error = relative_error(fused.forward(layers, x), want);
  double bf16_error = 0;
  {
    InferenceScope scope(Precision::bf16);
    const auto got = fused.forward(layers, x);
    EXPECT_EQ(got.scalar_type(), torch::kFloat);
    bf16_error = relative_error(got, want);
  }
  // bf16 keeps 8 bits of mantissa (relative rounding 2^-9 = 2e-3 per value); three layers of
  // rounded inputs and weights stay within a few of those, and are far coarser than float32.
  EXPECT_LT(bf16_error, 2e-2);
  EXPECT_GT(bf16_error, 10 * f32_error);
  EXPECT_LT(relative_error(fused.forward(layers, x), want), 2e-5);  // back to f32 after the scope
}

TEST_F(Fused, MlpWithoutGradientsTakesTheFusedPathWithTheSameValues) {
  Mlp mlp(MlpSpec::uniform(9, 4, 64, 3, Activation::silu, Activation::tanh));
  auto gen = make_generator(11);
  init_default(*mlp, gen);
  const auto x = at::normal(0.0, 1.0, {2, 5, 9}, gen);  // leading dimensions are kept
  const auto with_grad = mlp->forward(x);
  at::Tensor without;
  {
    c10::InferenceMode inference;
    without = mlp->forward(x);
  }
  ASSERT_EQ(without.sizes(), with_grad.sizes());
  EXPECT_LT(relative_error(without, with_grad.detach().to(torch::kDouble)), 2e-5);
}

TEST(Precision, NamesAndBadValues) {
  EXPECT_EQ(parse_precision("f32", "planning.precision"), Precision::f32);
  EXPECT_EQ(parse_precision("bf16", "planning.precision"), Precision::bf16);
  EXPECT_STREQ(precision_name(Precision::bf16), "bf16");
  try {
    parse_precision("fp16", "planning.precision");
    FAIL() << "fp16 accepted";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("planning.precision"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ndrl::nn
