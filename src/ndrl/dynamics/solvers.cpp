#include "ndrl/dynamics/solvers.hpp"

#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"

namespace ndrl::dynamics {

Solver parse_solver(const std::string& name, const std::string& field) { return parse_enum<Solver>(field, name); }

const char* solver_name(Solver s) { return enum_name(s); }

at::Tensor ode_step(Solver solver, const VectorField& f, const at::Tensor& y, double h) {
  switch (solver) {
    case Solver::euler: return y + h * f(y);
    case Solver::rk4: {
      const auto k1 = f(y);
      const auto k2 = f(y + (h / 2) * k1);
      const auto k3 = f(y + (h / 2) * k2);
      const auto k4 = f(y + h * k3);
      return y + (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    case Solver::rk4_38: {
      // Each stage input is built by one out-of-place add and in-place axpys on that fresh
      // tensor (nothing saved for backward is overwritten): 10 element-wise passes, not 16.
      const auto k1 = f(y);
      const auto k2 = f(torch::add(y, k1, h / 3));
      const auto k3 = f(torch::add(y, k2, h).sub_(k1, h / 3));
      const auto k4 = f(torch::add(y, k1, h).sub_(k2, h).add_(k3, h));
      return torch::add(y, k1, h / 8).add_(k2, 3 * h / 8).add_(k3, 3 * h / 8).add_(k4, h / 8);
    }
  }
  return y;
}

at::Tensor ode_integrate(Solver solver, const VectorField& f, const at::Tensor& y, double dt, int substeps) {
  const double h = dt / substeps;
  at::Tensor out = y;
  for (int i = 0; i < substeps; ++i) out = ode_step(solver, f, out, h);
  return out;
}

at::Tensor euler_maruyama_step(const VectorField& drift, const VectorField& diffusion, const at::Tensor& y, double h,
                               const at::Tensor& eps) {
  auto out = y + h * drift(y);
  if (!eps.defined()) return out;
  const auto dw = std::sqrt(h) * (eps.dim() == y.dim() ? eps : eps.unsqueeze(-1));
  return out + diffusion(y) * dw;
}

}  // namespace ndrl::dynamics
