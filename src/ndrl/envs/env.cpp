#include "ndrl/envs/env.hpp"

namespace ndrl::envs {

const char* family_name(Family family) {
  for (const auto& [f, name] : enum_names(Family{}))
    if (f == family) return name;
  return "?";
}

const char* dim_kind_name(DimKind kind) {
  switch (kind) {
    case DimKind::position: return "position";
    case DimKind::angle: return "angle";
    case DimKind::velocity: return "velocity";
    case DimKind::angular_velocity: return "angular_velocity";
  }
  return "?";
}

Action uniform_action(const EnvSpec& spec, Rng& rng) {
  Action a(static_cast<std::size_t>(spec.act_dim));
  for (std::size_t j = 0; j < a.size(); ++j) a[j] = static_cast<float>(rng.uniform(spec.act_low[j], spec.act_high[j]));
  return a;
}

int EnvSpec::obs_index_of(int full) const {
  for (int i = 0; i < obs_dim; ++i)
    if (full_obs_index[static_cast<std::size_t>(i)] == full) return i;
  return -1;
}

}  // namespace ndrl::envs
