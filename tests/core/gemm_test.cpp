// The interposed GEMM backend (core/gemm.hpp) against a product computed in double by hand.
#include "ndrl/core/gemm.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace ndrl::gemm {
namespace {

// Column-major Fortran semantics, in double: C = alpha op(A) op(B) + beta C, beta = 0 ignoring C.
std::vector<double> reference(char ta, char tb, int m, int n, int k, float alpha, const std::vector<float>& a, int lda,
                              const std::vector<float>& b, int ldb, float beta, const std::vector<float>& c, int ldc) {
  std::vector<double> out(c.begin(), c.end());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      double sum = 0.0;
      for (int p = 0; p < k; ++p) {
        const double av = ta == 'N' ? a[static_cast<std::size_t>(i + p * lda)] : a[static_cast<std::size_t>(p + i * lda)];
        const double bv = tb == 'N' ? b[static_cast<std::size_t>(p + j * ldb)] : b[static_cast<std::size_t>(j + p * ldb)];
        sum += av * bv;
      }
      const std::size_t at = static_cast<std::size_t>(i + j * ldc);
      out[at] = alpha * sum + (beta == 0.0f ? 0.0 : beta * static_cast<double>(c[at]));
    }
  return out;
}

std::vector<float> random_values(std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

struct Shape {
  int m, n, k;
};

// Every transposition, odd and degenerate shapes, leading dimensions larger than the rows (the
// padding of C must stay as it was), and beta = 0 over NaN (BLAS ignores C then).
void check_backend(Backend backend) {
  std::mt19937 rng(7);
  const std::vector<Shape> shapes{{1, 1, 1}, {17, 3, 5}, {3, 17, 1}, {64, 48, 33}, {255, 7, 130}, {1, 200, 9}, {0, 5, 3},
                                  {4, 0, 3}, {6, 5, 0}};
  for (char ta : {'N', 'T'})
    for (char tb : {'N', 'T'})
      for (const auto& s : shapes)
        for (float beta : {0.0f, 0.5f}) {
          SCOPED_TRACE(testing::Message() << ta << tb << " m=" << s.m << " n=" << s.n << " k=" << s.k << " beta=" << beta);
          const int pad = 3;
          const int lda = (ta == 'N' ? s.m : s.k) + pad, ldb = (tb == 'N' ? s.k : s.n) + pad, ldc = s.m + pad;
          const auto a = random_values(static_cast<std::size_t>(lda) * (ta == 'N' ? std::max(s.k, 1) : std::max(s.m, 1)), rng);
          const auto b = random_values(static_cast<std::size_t>(ldb) * (tb == 'N' ? std::max(s.n, 1) : std::max(s.k, 1)), rng);
          auto c = random_values(static_cast<std::size_t>(ldc) * std::max(s.n, 1), rng);
          if (beta == 0.0f)
            for (int j = 0; j < s.n; ++j)
              for (int i = 0; i < s.m; ++i) c[static_cast<std::size_t>(i + j * ldc)] = std::numeric_limits<float>::quiet_NaN();
          const auto want = reference(ta, tb, s.m, s.n, s.k, 1.25f, a, lda, b, ldb, beta, c, ldc);
          auto got = c;
          sgemm_with(backend, ta, tb, s.m, s.n, s.k, 1.25f, a.data(), lda, b.data(), ldb, beta, got.data(), ldc);
          for (std::size_t i = 0; i < got.size(); ++i) {
            const bool in_c = static_cast<int>(i % ldc) < s.m && static_cast<int>(i / ldc) < s.n;
            if (!in_c) {
              ASSERT_EQ(std::memcmp(&got[i], &c[i], sizeof(float)), 0) << "padding of C changed at " << i;
              continue;
            }
            // float32 products of k terms of magnitude <= 1.25: error well under 1e-5 k.
            ASSERT_NEAR(got[i], want[i], 1e-5 * (s.k + 1)) << "element " << i;
          }
        }
}

TEST(Gemm, OpenBlasMatchesTheReference) { check_backend(Backend::openblas); }

TEST(Gemm, OneDnnMatchesTheReference) {
  if (backend().backend != Backend::onednn) GTEST_SKIP() << "oneDNN is not this process's backend: " << backend().reason;
  check_backend(Backend::onednn);
}

TEST(Gemm, LibTorchProductsGoThroughTheInterposedSgemm) {
  torch::NoGradGuard no_grad;
  const auto a = torch::randn({40, 30}), b = torch::randn({30, 20});
  const auto before = interposed_calls();
  const auto c = torch::mm(a, b);
  EXPECT_GT(interposed_calls(), before);
  const auto want = torch::mm(a.to(torch::kDouble), b.to(torch::kDouble));
  EXPECT_LT((c.to(torch::kDouble) - want).abs().max().item<double>(), 1e-4);
  // Transposed and strided views, as autograd's backward passes make them.
  const auto at = torch::randn({30, 40}).t(), bt = torch::randn({20, 30}).t();
  const auto wide = torch::randn({40, 64}).slice(1, 0, 30);
  for (const auto& [x, y] : {std::pair{at, b}, std::pair{a, bt}, std::pair{at, bt}, std::pair{wide, b}}) {
    const auto got = torch::mm(x, y);
    const auto ref = torch::mm(x.to(torch::kDouble), y.to(torch::kDouble));
    EXPECT_LT((got.to(torch::kDouble) - ref).abs().max().item<double>(), 1e-4);
  }
}

TEST(Gemm, TheSameProductGivesTheSameBits) {
  torch::NoGradGuard no_grad;
  torch::manual_seed(3);
  const auto a = torch::randn({1700, 256}), b = torch::randn({256, 256});
  EXPECT_TRUE(torch::equal(torch::mm(a, b), torch::mm(a, b)));
}

}  // namespace
}  // namespace ndrl::gemm
