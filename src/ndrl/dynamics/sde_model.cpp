#include "ndrl/dynamics/sde_model.hpp"

#include <torch/torch.h>

#include <limits>

#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {

SdeModel::SdeModel(ModelDims dims) : TransitionModel(dims) {}

void SdeModel::register_clip_bounds() {
  const int S = dims().obs_dim;
  clip_low_ = register_buffer("clip_low", torch::full({S}, -std::numeric_limits<float>::infinity()));
  clip_high_ = register_buffer("clip_high", torch::full({S}, std::numeric_limits<float>::infinity()));
}

void SdeModel::set_clip_bounds(const at::Tensor& low, const at::Tensor& high) {
  torch::NoGradGuard no_grad;
  clip_low_.copy_(low);
  clip_high_.copy_(high);
}

void SdeModel::add_generator_part(std::shared_ptr<torch::nn::Module> part) { generator_parts_.push_back(std::move(part)); }

std::vector<at::Tensor> SdeModel::generator_parameters() {
  std::vector<at::Tensor> params;
  for (const auto& part : generator_parts_) {
    const auto p = part->parameters();
    params.insert(params.end(), p.begin(), p.end());
  }
  return params;
}

void SdeModel::init_generator(at::Generator& gen) {
  for (const auto& part : generator_parts_) nn::init_default(*part, gen);
}

at::Tensor SdeModel::clip(const at::Tensor& s) const { return torch::max(torch::min(s, clip_high_), clip_low_); }

}  // namespace ndrl::dynamics
