// Fixed-step integrators for autonomous vector fields y' = f(y) (the action is held constant
// over an env step, so it is captured by the field).
#pragma once

#include <ATen/core/Tensor.h>

#include <array>
#include <functional>
#include <string>

namespace ndrl::dynamics {

using VectorField = std::function<at::Tensor(const at::Tensor&)>;

enum class Solver {
  euler,   // y + h f(y)
  rk4,     // classical Runge-Kutta (1, 2, 2, 1) / 6
  rk4_38,  // the 3/8-rule variant (torchdiffeq's fixed-grid "rk4", used by the latent ODE)
};
inline constexpr std::array<std::pair<Solver, const char*>, 3> enum_names(Solver) {
  return {{{Solver::euler, "euler"}, {Solver::rk4, "rk4"}, {Solver::rk4_38, "rk4_38"}}};
}
Solver parse_solver(const std::string& name, const std::string& field);
const char* solver_name(Solver s);

// One step of size h.
at::Tensor ode_step(Solver solver, const VectorField& f, const at::Tensor& y, double h);
// `substeps` steps of size dt / substeps (integrator steps per env step).
at::Tensor ode_integrate(Solver solver, const VectorField& f, const at::Tensor& y, double dt, int substeps = 1);

// One Euler-Maruyama step y + h f(y) + g(y) * dW with dW = sqrt(h) * eps. eps is [B] (scalar
// noise: one Brownian motion per sample shared by every dimension), [B, D] (diagonal), or
// undefined (no noise: an Euler step of the drift).
at::Tensor euler_maruyama_step(const VectorField& drift, const VectorField& diffusion, const at::Tensor& y, double h,
                               const at::Tensor& eps);

}  // namespace ndrl::dynamics
