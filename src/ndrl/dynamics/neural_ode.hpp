// N-ODE: ds/dt = f([a; s]) in model coordinates, integrated over one env step
// (envs-and-cartpole.md §4, mujoco-pipeline.md §3.1). Action first, then state; autonomous.
#pragma once

#include <string>

#include "ndrl/dynamics/solvers.hpp"
#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/nn/mlp.hpp"

namespace ndrl::dynamics {

struct NeuralOdeConfig {
  int width = 100;
  int n_hidden = 3;  // MuJoCo 3 x 100; the CartPole preset uses 4 x 100
  std::string activation = "leaky_relu";
  std::string solver = "euler";
  int substeps = 1;  // integrator steps per env step

  template <class V>
  void fields(V& v) {
    v("width", width);
    v("n_hidden", n_hidden);
    v("activation", activation);
    v("solver", solver);
    v("substeps", substeps);
  }
  void validate(const std::string& prefix) const;
};

class NeuralOde : public TransitionModel {
 public:
  NeuralOde(ModelDims dims, const NeuralOdeConfig& config);
  std::string kind() const override { return "ode"; }

  // The vector field at (a, s): [B, S].
  at::Tensor drift(const at::Tensor& action, const at::Tensor& obs);
  // The deterministic step s' = solve(f(a, .), s, dt).
  at::Tensor next(const at::Tensor& obs, const at::Tensor& action);
  ModelState step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) override;

  nn::Mlp& field() { return field_; }
  const NeuralOdeConfig& config() const { return config_; }

 private:
  NeuralOdeConfig config_;
  Solver solver_;
  nn::Mlp field_{nullptr};
};

}  // namespace ndrl::dynamics
