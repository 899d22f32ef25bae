#include "ndrl/nn/mlp.hpp"

#include <cstring>

#include <torch/torch.h>

#include "ndrl/core/config.hpp"
#include "ndrl/nn/fused.hpp"

namespace ndrl::nn {

Activation parse_activation(const std::string& name, const std::string& field) { return parse_enum<Activation>(field, name); }

const char* activation_name(Activation a) { return enum_name(a); }

MlpSpec MlpSpec::uniform(int in, int out, int width, int n_hidden, Activation act, Activation out_act) {
  MlpSpec s;
  s.in = in;
  s.out = out;
  s.hidden.assign(static_cast<std::size_t>(n_hidden), width);
  s.activation = act;
  s.output_activation = out_act;
  return s;
}

namespace {
// tanh(x) = 2 sigmoid(2x) - 1, in place. LibTorch 1.13's vectorised tanh (Sleef, 1 ulp) is slow:
// on a [1700, 128] activation it costs 524 us on AVX2, as much as the [1700, 128] x [128, 128]
// product before it (618 us), and it was 30% of the latent models' planning step
// (bench_planner, perf). This form takes 278 us (AVX2; 181 against 279 us with AVX-512), with an
// absolute error below 2e-7. Used only where no gradient is recorded, so training keeps the
// exact op and its backward.
torch::Tensor tanh_by_sigmoid_(torch::Tensor& x) { return x.mul_(2.0).sigmoid_().mul_(2.0).sub_(1.0); }
}  // namespace

torch::Tensor activate(torch::Tensor x, Activation a) {
  const bool in_place = !(torch::GradMode::is_enabled() && x.requires_grad());
  switch (a) {
    case Activation::none: return x;
    case Activation::relu: return in_place ? x.relu_() : torch::relu(x);
    case Activation::leaky_relu: return in_place ? torch::leaky_relu_(x, 0.2) : torch::leaky_relu(x, 0.2);
    case Activation::tanh: return in_place ? tanh_by_sigmoid_(x) : torch::tanh(x);
    case Activation::silu: return in_place ? torch::silu_(x) : torch::silu(x);
  }
  return x;
}

MlpImpl::MlpImpl(MlpSpec spec) : spec_(std::move(spec)), fused_(std::make_shared<FusedMlp>()) {
  int fan_in = spec_.in;
  for (std::size_t i = 0; i <= spec_.hidden.size(); ++i) {
    const int width = i < spec_.hidden.size() ? spec_.hidden[i] : spec_.out;
    layers_.push_back(register_module("linear" + std::to_string(i), torch::nn::Linear(fan_in, width)));
    if (spec_.layer_norm && i < spec_.hidden.size())
      norms_.push_back(register_module("norm" + std::to_string(i),
                                       torch::nn::LayerNorm(torch::nn::LayerNormOptions({width}))));
    fan_in = width;
  }
}

bool MlpImpl::fold_tanh() const {
  return spec_.activation == Activation::tanh && !spec_.layer_norm && !spec_.hidden.empty() &&
         !torch::GradMode::is_enabled();
}

const std::vector<std::pair<torch::Tensor, torch::Tensor>>& MlpImpl::folded() {
  auto same = [](const torch::Tensor& a, const torch::Tensor& b) {
    if (a.sizes() != b.sizes() || a.scalar_type() != b.scalar_type()) return false;
    if (a.is_cpu() && b.is_cpu() && a.is_contiguous() && b.is_contiguous())
      return std::memcmp(a.data_ptr(), b.data_ptr(), a.numel() * a.element_size()) == 0;
    return torch::equal(a, b);
  };
  bool fresh = !folded_.empty() && folded_from_.size() == 2 * layers_.size();
  for (std::size_t i = 0; fresh && i < layers_.size(); ++i)
    fresh = same(layers_[i]->weight, folded_from_[2 * i]) && same(layers_[i]->bias, folded_from_[2 * i + 1]);
  if (fresh) return folded_;
  torch::NoGradGuard no_grad;
  folded_from_.clear();
  for (const auto& l : layers_) {
    folded_from_.push_back(l->weight.detach().clone());
    folded_from_.push_back(l->bias.detach().clone());
  }
  const std::size_t n_hidden = spec_.hidden.size();
  folded_.clear();
  for (std::size_t i = 0; i <= n_hidden; ++i) {
    const auto& w = layers_[i]->weight;  // [out, in]
    auto b = layers_[i]->bias.clone();
    auto wt = w.t().clone();  // [in, out]
    if (i > 0) {              // the input is s = (tanh + 1) / 2: W tanh + b = 2W s + (b - W 1)
      b.sub_(w.sum(1));
      wt.mul_(2.0);
    }
    if (i < n_hidden) {  // sigmoid(2h) follows
      wt.mul_(2.0);
      b.mul_(2.0);
    }
    folded_.emplace_back(wt.contiguous(), b);
  }
  return folded_;
}

torch::Tensor MlpImpl::forward_folded(torch::Tensor x) {
  const auto& f = folded();
  const std::size_t n_hidden = spec_.hidden.size();
  for (std::size_t i = 0; i < n_hidden; ++i) x = torch::addmm(f[i].second, x.reshape({-1, x.size(-1)}), f[i].first).sigmoid_();
  const auto& last = f[n_hidden];
  auto out = torch::addmm(last.second, x, last.first);
  return out;
}

bool MlpImpl::use_fused(const torch::Tensor& x) const {
  return !spec_.layer_norm && x.dim() >= 1 && runs_fused(x);
}

torch::Tensor MlpImpl::forward_fused(const torch::Tensor& x) {
  std::vector<DenseLayer> dense;
  dense.reserve(layers_.size());
  for (std::size_t i = 0; i < layers_.size(); ++i)
    dense.push_back({layers_[i]->weight, layers_[i]->bias,
                     i < spec_.hidden.size() ? spec_.activation : spec_.output_activation});
  auto shape = x.sizes().vec();
  shape.back() = spec_.out;
  return fused_->forward(dense, x.reshape({-1, x.size(-1)})).view(shape);
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  if (use_fused(x)) return forward_fused(x);
  if (fold_tanh()) {
    auto shape = x.sizes().vec();
    shape.back() = spec_.out;
    return activate(forward_folded(x).view(shape), spec_.output_activation);
  }
  const std::size_t n_hidden = spec_.hidden.size();
  for (std::size_t i = 0; i < n_hidden; ++i) {
    x = layers_[i]->forward(x);
    if (spec_.layer_norm) x = norms_[i]->forward(x);
    x = activate(x, spec_.activation);
  }
  x = layers_[n_hidden]->forward(x);
  return activate(x, spec_.output_activation);
}

std::int64_t count_parameters(const torch::nn::Module& module) {
  std::int64_t n = 0;
  for (const auto& p : module.parameters())
    if (p.requires_grad()) n += p.numel();
  return n;
}

}  // namespace ndrl::nn
