#include "ndrl/envs/cartpole.hpp"

#include <algorithm>
#include <cmath>

#include "ndrl/core/config.hpp"

namespace ndrl::envs {

using C = CartPoleConstants;

void CartPoleParams::validate(const std::string& prefix) const {
  require(force_mag > 0, join_field(prefix, "force_mag"), force_mag, "must be > 0");
  require(noise_std >= 0, join_field(prefix, "noise_std"), noise_std, "must be >= 0");
  require(pole_length > 0 && pole_length <= 100, join_field(prefix, "pole_length"), pole_length,
          "must be in (0, 100] metres");
  require(max_episode_steps >= 1, join_field(prefix, "max_episode_steps"), max_episode_steps,
          "must be >= 1");
}

const std::vector<CartPoleVariant>& cartpole_variants() {
  static const std::vector<CartPoleVariant> variants = [] {
    CartPoleParams det;  // force 10, no noise, L = 1
    CartPoleParams stoch = det;
    stoch.force_mag = 20.0;
    stoch.noise_std = 12.0;
    CartPoleParams mild = det;
    mild.noise_std = 2.0;
    return std::vector<CartPoleVariant>{
        {"det-cartpole", "deterministic continuous CartPole, force 10 (adaptation source)", det},
        {"stoch-cartpole", "stochastic CartPole, force 20, noise std 12 (transition modelling, Fig. 3)", stoch},
        {"stoch-cartpole-f10s2", "stochastic CartPole, force 10, noise std 2 (stochastic adaptation source)", mild},
        {"det-cartpole-varlen", "deterministic CartPole with pole length option (adaptation target)", det},
        {"stoch-cartpole-varlen", "stochastic CartPole, force 10, noise std 2, pole length option", mild},
    };
  }();
  return variants;
}

std::unique_ptr<CartPole> make_cartpole(const std::string& name, const YAML::Node& options,
                                        std::uint64_t seed) {
  for (const auto& variant : cartpole_variants()) {
    if (name != variant.name) continue;
    CartPoleParams params = variant.params;
    ConfigReader::read(options, "env_options", params);
    params.validate("env_options");
    return std::make_unique<CartPole>(name, params, seed);
  }
  return nullptr;
}

CartPole::CartPole(std::string name, CartPoleParams params, std::uint64_t seed)
    : params_(params), reset_rng_(0), noise_rng_(0) {
  params_.validate("env_options");
  spec_.name = std::move(name);
  spec_.family = Family::cartpole;
  spec_.obs_dim = 4;
  spec_.act_dim = 1;
  spec_.dt_s = C::tau_s;
  spec_.max_episode_steps = params_.max_episode_steps;
  spec_.obs_labels = {"x", "x_dot", "theta", "theta_dot"};
  spec_.obs_kinds = {DimKind::position, DimKind::velocity, DimKind::angle, DimKind::angular_velocity};
  spec_.full_obs_index = {0, 1, 2, 3};
  spec_.full_obs_dim = 4;
  spec_.act_low = {-1.0f};
  spec_.act_high = {1.0f};
  spec_.can_terminate = true;
  reseed(seed);
}

void CartPole::reseed(std::uint64_t seed) {
  reset_rng_ = Rng::derive(seed, "env.reset");
  noise_rng_ = Rng::derive(seed, "env.noise");
}

double CartPole::force_for_action(double action, double force_mag) {
  const double direction = action < 0.0 ? -1.0 : 1.0;
  const double power = std::clamp(std::fabs(action), 0.5, 1.0);
  return force_mag * direction * power;
}

double CartPole::pole_mass_length() const {
  return params_.recompute_pml ? C::pole_mass * params_.pole_length / 2.0 : C::pole_mass * 0.5;
}

CartPoleState CartPole::integrate(const CartPoleState& s, double force, double xi) const {
  const double half_length = params_.pole_length / 2.0;
  const double pml = pole_mass_length();
  const double cos_t = std::cos(s[2]);
  const double sin_t = std::sin(s[2]);
  const double temp = (force + pml * s[3] * s[3] * sin_t) / C::total_mass;
  const double theta_acc = (C::gravity * sin_t - cos_t * temp) /
                           (half_length * (4.0 / 3.0 - C::pole_mass * cos_t * cos_t / C::total_mass));
  double x_acc = temp - pml * theta_acc * cos_t / C::total_mass;
  // Force noise enters the cart acceleration only, after theta_acc (spec §1.1.3).
  x_acc += (params_.noise_mean + params_.noise_std * xi) / C::total_mass;
  return {s[0] + C::tau_s * s[1], s[1] + C::tau_s * x_acc, s[2] + C::tau_s * s[3],
          s[3] + C::tau_s * theta_acc};
}

bool CartPole::out_of_bounds(const CartPoleState& s) {
  return s[0] < -C::x_threshold || s[0] > C::x_threshold || s[2] < -C::theta_threshold_rad ||
         s[2] > C::theta_threshold_rad;
}

Obs CartPole::observe() const {
  return {static_cast<float>(state_[0]), static_cast<float>(state_[1]), static_cast<float>(state_[2]),
          static_cast<float>(state_[3])};
}

Obs CartPole::reset(std::optional<std::uint64_t> seed) {
  if (seed) reseed(*seed);
  for (auto& v : state_)
    v = static_cast<double>(static_cast<float>(reset_rng_.uniform(-C::reset_bound, C::reset_bound)));
  steps_ = 0;
  return observe();
}

Obs CartPole::reset_to(const CartPoleState& state) {
  state_ = state;
  steps_ = 0;
  return observe();
}

StepResult CartPole::step(const Action& action) {
  const double force = force_for_action(action.at(0), params_.force_mag);
  const double xi = params_.noise_std > 0.0 ? noise_rng_.normal() : 0.0;
  state_ = integrate(state_, force, xi);
  ++steps_;
  StepResult result;
  result.obs = observe();
  result.terminated = out_of_bounds(state_);
  result.truncated = steps_ >= params_.max_episode_steps;
  result.reward = 1.0;
  return result;
}

}  // namespace ndrl::envs
