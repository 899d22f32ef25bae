// Env names -> factories. Every environment of the paper is built through make_env.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ndrl/envs/env.hpp"

namespace ndrl::envs {

struct EnvEntry {
  std::string name;
  std::string description;
};

const std::vector<EnvEntry>& env_entries();
std::vector<std::string> env_names();

// Builds env `name` with `options` (its parameter struct's keys, e.g. noise_std, pole_length)
// over the variant's defaults. Unknown names and keys are BadInput with the nearest name.
std::unique_ptr<Env> make_env(const std::string& name, const YAML::Node& options, std::uint64_t seed);
inline std::unique_ptr<Env> make_env(const std::string& name, std::uint64_t seed) {
  return make_env(name, YAML::Node(), seed);
}

}  // namespace ndrl::envs
