// Continuous CartPole (envs-and-cartpole.md §1.1, §2): deterministic, stochastic (force noise
// on the cart acceleration) and varying pole length, one explicit Euler step per env step.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "ndrl/core/rng.hpp"
#include "ndrl/envs/env.hpp"

namespace ndrl::envs {

struct CartPoleParams {
  double force_mag = 10.0;
  double noise_std = 0.0;    // sigma_n of the cart-force noise; 0 = deterministic
  double noise_mean = 0.0;   // mu_n
  double pole_length = 1.0;  // L; the half length l = L / 2
  // false (the authors' code): the pole mass-length product stays 0.1 * 0.5 = 0.05 for every
  // L (spec §2.1, D4); true: recomputed as m_p * L / 2.
  bool recompute_pml = false;
  int max_episode_steps = 500;

  template <class V>
  void fields(V& v) {
    v("force_mag", force_mag);
    v("noise_std", noise_std);
    v("noise_mean", noise_mean);
    v("pole_length", pole_length);
    v("recompute_pml", recompute_pml);
    v("max_episode_steps", max_episode_steps);
  }
  void validate(const std::string& prefix) const;
};

// Fixed physical constants (spec §1.1.1).
struct CartPoleConstants {
  static constexpr double gravity = 9.8;
  static constexpr double cart_mass = 1.0;
  static constexpr double pole_mass = 0.1;
  static constexpr double total_mass = cart_mass + pole_mass;
  static constexpr double tau_s = 0.02;
  static constexpr double x_threshold = 2.4;
  static constexpr double theta_threshold_rad = 12.0 * 2.0 * 3.14159265358979323846 / 360.0;
  static constexpr double reset_bound = 0.05;
};

using CartPoleState = std::array<double, 4>;  // [x, x_dot, theta, theta_dot]

class CartPole final : public Env {
 public:
  CartPole(std::string name, CartPoleParams params, std::uint64_t seed);

  const EnvSpec& spec() const override { return spec_; }
  Obs reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(const Action& action) override;
  int elapsed_steps() const override { return steps_; }

  // Starts an episode from a given state instead of the reset distribution.
  Obs reset_to(const CartPoleState& state);
  const CartPoleState& state() const { return state_; }
  const CartPoleParams& params() const { return params_; }

  // The applied force for a continuous action (spec §1.1.2): sign(a) (a = 0 gives +1) times
  // clip(|a|, 0.5, 1) times force_mag.
  static double force_for_action(double action, double force_mag);
  // The pole mass-length product used in the equations.
  double pole_mass_length() const;
  // One Euler step of the dynamics with a given noise draw xi (0 for the deterministic case).
  CartPoleState integrate(const CartPoleState& s, double force, double xi) const;
  static bool out_of_bounds(const CartPoleState& s);

 private:
  void reseed(std::uint64_t seed);
  Obs observe() const;

  EnvSpec spec_;
  CartPoleParams params_;
  Rng reset_rng_, noise_rng_;
  CartPoleState state_{};
  int steps_ = 0;
};

// name -> default parameters, for the variants the paper's experiments use (spec §1.1.4).
struct CartPoleVariant {
  const char* name;
  const char* description;
  CartPoleParams params;
};
const std::vector<CartPoleVariant>& cartpole_variants();

// Builds a registered variant, applying `options` (CartPoleParams keys) on top of its defaults.
std::unique_ptr<CartPole> make_cartpole(const std::string& name, const YAML::Node& options,
                                        std::uint64_t seed);

}  // namespace ndrl::envs
