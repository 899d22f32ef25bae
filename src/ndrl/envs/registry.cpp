#include "ndrl/envs/registry.hpp"

#include "ndrl/core/error.hpp"
#include "ndrl/envs/cartpole.hpp"
#include "ndrl/envs/mujoco_env.hpp"

namespace ndrl::envs {

const std::vector<EnvEntry>& env_entries() {
  static const std::vector<EnvEntry> entries = [] {
    std::vector<EnvEntry> all;
    for (const auto& v : cartpole_variants()) all.push_back({v.name, v.description});
    for (const auto& v : mujoco_variants()) all.push_back({v.name, v.description});
    return all;
  }();
  return entries;
}

std::vector<std::string> env_names() {
  std::vector<std::string> names;
  for (const auto& e : env_entries()) names.push_back(e.name);
  return names;
}

std::unique_ptr<Env> make_env(const std::string& name, const YAML::Node& options, std::uint64_t seed) {
  if (options && !options.IsNull() && !options.IsMap())
    throw BadInput("env options for '" + name + "' must be a map of settings");
  if (auto env = make_cartpole(name, options, seed)) return env;
  if (auto env = make_mujoco_env(name, options, seed)) return env;
  throw_unknown_name("env", name, env_names());
}

}  // namespace ndrl::envs
