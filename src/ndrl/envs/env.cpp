#include "ndrl/envs/env.hpp"

namespace ndrl::envs {

const char* dim_kind_name(DimKind kind) {
  switch (kind) {
    case DimKind::position: return "position";
    case DimKind::angle: return "angle";
    case DimKind::velocity: return "velocity";
    case DimKind::angular_velocity: return "angular_velocity";
  }
  return "?";
}

int EnvSpec::obs_index_of(int full) const {
  for (int i = 0; i < obs_dim; ++i)
    if (full_obs_index[static_cast<std::size_t>(i)] == full) return i;
  return -1;
}

}  // namespace ndrl::envs
