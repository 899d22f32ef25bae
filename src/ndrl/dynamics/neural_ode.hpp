// N-ODE: ds/dt = f([a; s]) in model coordinates, integrated over one env step
// (envs-and-cartpole.md §4, mujoco-pipeline.md §3.1). Action first, then state; autonomous.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ndrl/dynamics/solvers.hpp"
#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/nn/mlp.hpp"

namespace ndrl::dynamics {

struct NeuralOdeConfig {
  int width = 100;
  int n_hidden = 3;  // MuJoCo 3 x 100; the CartPole preset uses 4 x 100
  nn::Activation activation = nn::Activation::leaky_relu;
  Solver solver = Solver::euler;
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

// Adaptation to a changed env (envs-and-cartpole.md §9.2, the authors' code): the drift becomes
// f_tar(a, s) = R([f_src(a, s); a]) with the source field f_src frozen and only the remap R
// trained. The paper instead fine-tunes the final layer (D5).
// How the remap starts: default, PyTorch's default init (the code); identity, R(f, a) = f exactly
// (needs n_hidden 1, leaky_relu or relu, width >= 2 S), so adaptation starts at the source drift.
enum class RemapInit { standard, identity };
inline constexpr std::array<std::pair<RemapInit, const char*>, 2> enum_names(RemapInit) {
  return {{{RemapInit::standard, "default"}, {RemapInit::identity, "identity"}}};
}

struct RemapConfig {
  int width = 64;
  int n_hidden = 1;
  nn::Activation activation = nn::Activation::leaky_relu;
  RemapInit init = RemapInit::standard;

  template <class V>
  void fields(V& v) {
    v("width", width);
    v("n_hidden", n_hidden);
    v("activation", activation);
    v("init", init);
  }
  void validate(const std::string& prefix, int obs_dim) const;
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

  // Wraps the drift in a remap R (see RemapConfig), freezes the field and returns R's
  // parameters; `gen` draws R's default init.
  std::vector<at::Tensor> add_remap(const RemapConfig& remap, at::Generator& gen);
  bool has_remap() const { return !remap_.is_empty(); }

  nn::Mlp& field() { return field_; }
  const NeuralOdeConfig& config() const { return config_; }

 private:
  NeuralOdeConfig config_;
  Solver solver_;
  nn::Mlp field_{nullptr};
  nn::Mlp remap_{nullptr};
};

}  // namespace ndrl::dynamics
