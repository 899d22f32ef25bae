// Weight initialisation from an explicit, seeded generator (never LibTorch's global one).
#pragma once

#include <ATen/core/Generator.h>
#include <torch/nn/module.h>

#include <cstdint>

namespace ndrl::nn {

// A CPU generator seeded from the config.
at::Generator make_generator(std::uint64_t seed);

// PyTorch's default for Linear, GRU and friends: every weight and bias ~ U(-1/sqrt(fan_in),
// 1/sqrt(fan_in)) where fan_in is the weight's second dimension (GRU: 1/sqrt(hidden) for all).
// LayerNorm: weight 1, bias 0.
void init_default(torch::nn::Module& module, at::Generator& gen);
// Xavier-uniform weights (gain 1) and zero biases for every Linear (SAC).
void init_xavier(torch::nn::Module& module, at::Generator& gen);

}  // namespace ndrl::nn
