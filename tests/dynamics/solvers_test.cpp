#include "ndrl/dynamics/solvers.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {
namespace {

// y' = A y, a lightly damped rotation; exact solution exp(A t) y0.
const auto A = torch::tensor({{0.0, 1.0}, {-1.0, -0.1}}, torch::kDouble);

double error_at_one(Solver solver, double h) {
  auto y = torch::tensor({{1.0, 0.0}}, torch::kDouble);  // [1, 2]
  const VectorField f = [](const at::Tensor& v) { return v.matmul(A.t()); };
  y = ode_integrate(solver, f, y, 1.0, static_cast<int>(std::lround(1.0 / h)));
  const auto exact = torch::matrix_exp(A).matmul(torch::tensor({1.0, 0.0}, torch::kDouble));
  return (y.squeeze(0) - exact).norm().item<double>();
}

}  // namespace

// Halving the step divides the global error by 2^order: ~2 for Euler, ~16 for RK4.
TEST(Solvers, EulerIsFirstOrder) {
  const double ratio = error_at_one(Solver::euler, 0.02) / error_at_one(Solver::euler, 0.01);
  EXPECT_NEAR(ratio, 2.0, 0.1);
}

TEST(Solvers, ClassicalRk4IsFourthOrder) {
  const double ratio = error_at_one(Solver::rk4, 0.1) / error_at_one(Solver::rk4, 0.05);
  EXPECT_NEAR(ratio, 16.0, 1.0);
}

TEST(Solvers, ThreeEighthsRk4IsFourthOrderAndDiffersFromClassical) {
  const double ratio = error_at_one(Solver::rk4_38, 0.1) / error_at_one(Solver::rk4_38, 0.05);
  EXPECT_NEAR(ratio, 16.0, 1.0);
  EXPECT_NE(error_at_one(Solver::rk4_38, 0.1), error_at_one(Solver::rk4, 0.1));
}

TEST(Solvers, SubstepsEqualSmallerSteps) {
  const VectorField f = [](const at::Tensor& v) { return -v.square(); };
  const auto y0 = torch::tensor({{0.7}}, torch::kDouble);
  auto manual = y0;
  for (int i = 0; i < 4; ++i) manual = manual + 0.025 * f(manual);
  EXPECT_TRUE(torch::equal(ode_integrate(Solver::euler, f, y0, 0.1, 4), manual));
}

// Euler-Maruyama on the Ornstein-Uhlenbeck SDE dy = -theta y dt + sigma dW: the scheme
// y' = (1 - theta h) y + sigma sqrt(h) eps has stationary variance sigma^2 h / (1 - (1 - theta h)^2).
TEST(Solvers, EulerMaruyamaReproducesTheOuStationaryVariance) {
  const double theta = 1.0, sigma = 0.5, h = 0.05;
  auto gen = nn::make_generator(3);
  const int paths = 20000;
  auto y = torch::zeros({paths, 1}, torch::kDouble);
  const VectorField drift = [&](const at::Tensor& v) { return -theta * v; };
  const VectorField diffusion = [&](const at::Tensor& v) { return torch::full_like(v, sigma); };
  for (int t = 0; t < 300; ++t)  // 15 s = 15 relaxation times
    y = euler_maruyama_step(drift, diffusion, y, h, at::normal(0.0, 1.0, {paths}, gen, y.options()));
  const double expected = sigma * sigma * h / (1 - (1 - theta * h) * (1 - theta * h));
  const double var = y.var().item<double>();
  // The sample variance of n Gaussian draws has relative standard error sqrt(2 / n) = 1%.
  EXPECT_NEAR(var, expected, 4 * expected * std::sqrt(2.0 / paths));
}

TEST(Solvers, ScalarNoiseIsSharedAcrossDimensionsDiagonalIsNot) {
  auto gen = nn::make_generator(4);
  const auto y = torch::zeros({1000, 2}, torch::kDouble);
  const VectorField zero = [](const at::Tensor& v) { return torch::zeros_like(v); };
  const VectorField unit = [](const at::Tensor& v) { return torch::ones_like(v); };
  const auto scalar = euler_maruyama_step(zero, unit, y, 0.01, at::normal(0.0, 1.0, {1000}, gen, y.options()));
  EXPECT_TRUE(torch::equal(scalar.select(1, 0), scalar.select(1, 1)));
  const auto diag = euler_maruyama_step(zero, unit, y, 0.01, at::normal(0.0, 1.0, {1000, 2}, gen, y.options()));
  const double corr = torch::corrcoef(diag.t())[0][1].item<double>();
  EXPECT_LT(std::fabs(corr), 4 / std::sqrt(1000.0));
  EXPECT_NEAR(diag.std().item<double>(), 0.1, 0.01);  // sqrt(h) with h = 0.01
}

}  // namespace ndrl::dynamics
