#include "ndrl/nn/init.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <cmath>

namespace ndrl::nn {

at::Generator make_generator(std::uint64_t seed) { return at::make_generator<at::CPUGeneratorImpl>(seed); }

void init_default(torch::nn::Module& module, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (auto& child : module.modules(/*include_self=*/true)) {
    if (auto* linear = child->as<torch::nn::Linear>()) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(linear->weight.size(1)));
      linear->weight.uniform_(-bound, bound, gen);
      if (linear->bias.defined()) linear->bias.uniform_(-bound, bound, gen);
    } else if (auto* gru = child->as<torch::nn::GRU>()) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(gru->options.hidden_size()));
      for (auto& p : gru->parameters(/*recurse=*/false)) p.uniform_(-bound, bound, gen);
    } else if (auto* norm = child->as<torch::nn::LayerNorm>()) {
      norm->weight.fill_(1.0);
      norm->bias.zero_();
    }
  }
}

void init_xavier(torch::nn::Module& module, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (auto& child : module.modules(/*include_self=*/true)) {
    if (auto* linear = child->as<torch::nn::Linear>()) {
      const double fan_in = static_cast<double>(linear->weight.size(1));
      const double fan_out = static_cast<double>(linear->weight.size(0));
      const double bound = std::sqrt(6.0 / (fan_in + fan_out));
      linear->weight.uniform_(-bound, bound, gen);
      if (linear->bias.defined()) linear->bias.zero_();
    }
  }
}

}  // namespace ndrl::nn
