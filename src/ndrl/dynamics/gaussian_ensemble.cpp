#include "ndrl/dynamics/gaussian_ensemble.hpp"

#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/nn/fused.hpp"

namespace ndrl::dynamics {

void EnsembleConfig::validate(const std::string& prefix) const {
  require(members >= 1, join_field(prefix, "members"), members, "must be >= 1");
  require(elites >= 1 && elites <= members, join_field(prefix, "elites"), elites, "must be in [1, members]");
  require(!hidden.empty(), join_field(prefix, "hidden"), "[]", "must list at least one hidden width");
  for (std::size_t i = 0; i < hidden.size(); ++i)
    require(hidden[i] >= 1, join_field(prefix, "hidden") + "[" + std::to_string(i) + "]", hidden[i], "must be >= 1");
  require(max_logvar > min_logvar, join_field(prefix, "max_logvar"), max_logvar, "must be > min_logvar");
  require(weight_decay.size() == hidden.size() + 1, join_field(prefix, "weight_decay"), weight_decay.size(),
          "must list one coefficient per layer (hidden layers + output)");
  for (std::size_t i = 0; i < weight_decay.size(); ++i)
    require(weight_decay[i] >= 0.0, join_field(prefix, "weight_decay") + "[" + std::to_string(i) + "]",
            weight_decay[i], "must be >= 0");
  require(inference_chunk >= 0, join_field(prefix, "inference_chunk"), inference_chunk, "must be >= 0 (0 = no chunks)");
}

EnsembleData EnsembleData::index(const at::Tensor& rows) const {
  return {inputs.index_select(0, rows), targets.index_select(0, rows)};
}

EnsembleData make_ensemble_data(const at::Tensor& obs, const at::Tensor& action, const at::Tensor& reward,
                                const at::Tensor& next_obs) {
  const auto r = reward.dim() == 1 ? reward.unsqueeze(1) : reward;
  return {torch::cat({obs, action}, 1), torch::cat({r, next_obs - obs}, 1)};
}

namespace {

// Runs f(begin, end) over row ranges of at most `chunk` rows and concatenates along `dim`.
template <class F>
EnsemblePrediction chunked(std::int64_t rows, std::int64_t chunk, std::int64_t dim, F&& f) {
  if (chunk <= 0 || rows <= chunk) return f(0, rows);
  std::vector<at::Tensor> means, logvars;
  for (std::int64_t b = 0; b < rows; b += chunk) {
    auto p = f(b, std::min(b + chunk, rows));
    means.push_back(p.mean);
    logvars.push_back(p.logvar);
  }
  return {torch::cat(means, dim), torch::cat(logvars, dim)};
}

}  // namespace

std::int64_t padded_group_width(std::int64_t rows) {
  if (rows <= 32) {
    std::int64_t w = 1;
    while (w < rows) w *= 2;
    return w;
  }
  return (rows + 31) / 32 * 32;
}

GaussianEnsemble::GaussianEnsemble(ModelDims dims, const EnsembleConfig& config, at::Generator& gen)
    : TransitionModel(dims), config_(config) {
  config_.validate("model.ens");
  activation_ = config_.activation;
  const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
  std::int64_t fan_in = input_dim();
  for (std::size_t l = 0; l <= config_.hidden.size(); ++l) {
    const std::int64_t out = l < config_.hidden.size() ? config_.hidden[l] : 2 * output_dim();
    weights_.push_back(register_parameter("weight" + std::to_string(l), torch::empty({members(), fan_in, out}, opts)));
    biases_.push_back(register_parameter("bias" + std::to_string(l), torch::zeros({members(), 1, out}, opts)));
    fan_in = out;
  }
  auto max_lv = torch::full({1, output_dim()}, config_.max_logvar, opts);
  auto min_lv = torch::full({1, output_dim()}, config_.min_logvar, opts);
  if (config_.learnable_bounds) {
    max_logvar_ = register_parameter("max_logvar", max_lv);
    min_logvar_ = register_parameter("min_logvar", min_lv);
  } else {
    max_logvar_ = register_buffer("max_logvar", max_lv);
    min_logvar_ = register_buffer("min_logvar", min_lv);
  }
  input_mean_ = register_buffer("input_mean", torch::zeros({input_dim()}, opts));
  input_std_ = register_buffer("input_std", torch::ones({input_dim()}, opts));
  elite_index_ = register_buffer("elite_index", torch::arange(config_.elites, torch::kLong));
  reset_parameters(gen);
}

void GaussianEnsemble::reset_parameters(at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    auto& w = weights_[l];
    const double std = 1.0 / (2.0 * std::sqrt(static_cast<double>(w.size(1))));
    w.normal_(0.0, std, gen);
    if (config_.truncated_init) {
      // Redraw every value beyond 2 sigma until none is left (a truncated normal).
      for (auto outside = w.abs() > 2.0 * std; outside.any().item<bool>(); outside = w.abs() > 2.0 * std)
        w.copy_(torch::where(outside, torch::empty_like(w).normal_(0.0, std, gen), w));
    }
    biases_[l].zero_();
  }
}

void GaussianEnsemble::fit_input_scaler(const at::Tensor& inputs) {
  torch::NoGradGuard no_grad;
  const auto x = inputs.to(torch::kFloat64);
  const auto mean = x.mean(0);
  auto std = x.std(0, /*unbiased=*/false);
  std = torch::where(std < 1e-12, torch::ones_like(std), std);
  input_mean_.copy_(mean);
  input_std_.copy_(std);
}

at::Tensor GaussianEnsemble::scale_inputs(const at::Tensor& inputs) const { return (inputs - input_mean_) / input_std_; }

std::vector<std::int64_t> GaussianEnsemble::elites() const {
  const auto e = elite_index_.cpu().contiguous();
  return {e.data_ptr<std::int64_t>(), e.data_ptr<std::int64_t>() + e.numel()};
}

void GaussianEnsemble::set_elites(const std::vector<std::int64_t>& members) {
  require(static_cast<int>(members.size()) == n_elites(), "model.ens.elites", members.size(),
          "the elite set must have exactly `elites` members");
  std::vector<bool> seen(static_cast<std::size_t>(this->members()), false);
  for (auto m : members) {
    require(m >= 0 && m < this->members() && !seen[static_cast<std::size_t>(m)], "model.ens.elite_index", m,
            "must be distinct member indices in [0, members)");
    seen[static_cast<std::size_t>(m)] = true;
  }
  torch::NoGradGuard no_grad;
  elite_index_.copy_(torch::tensor(members, torch::kLong));
}

at::Tensor GaussianEnsemble::bound_logvar(const at::Tensor& raw) const {
  const auto upper = max_logvar_ - torch::softplus(max_logvar_ - raw);
  return min_logvar_ + torch::softplus(upper - min_logvar_);
}

EnsemblePrediction GaussianEnsemble::forward_members(const at::Tensor& scaled, const at::Tensor& subset) {
  const std::int64_t groups = subset.defined() ? subset.size(0) : members();
  const std::size_t last = weights_.size() - 1;
  const std::int64_t d = output_dim();
  if (nn::runs_fused(scaled)) {
    if (fused_.size() != static_cast<std::size_t>(members())) {
      fused_.clear();
      for (std::int64_t m = 0; m < members(); ++m) fused_.push_back(std::make_shared<nn::FusedMlp>());
    }
    std::vector<at::Tensor> outs;
    std::vector<nn::DenseLayer> layers(last + 1);
    for (std::int64_t g = 0; g < groups; ++g) {
      const std::int64_t m = subset.defined() ? subset[g].item<std::int64_t>() : g;
      for (std::size_t l = 0; l <= last; ++l)
        layers[l] = {weights_[l][m], biases_[l][m].view({-1}), l < last ? activation_ : nn::Activation::none, true};
      outs.push_back(fused_[static_cast<std::size_t>(m)]->forward(layers, scaled.dim() == 2 ? scaled : scaled[g]));
    }
    const auto h = torch::stack(outs);  // [G, B, 2 out]
    return {h.slice(-1, 0, d), bound_logvar(h.slice(-1, d, 2 * d))};
  }
  auto h = scaled.dim() == 2 ? scaled.unsqueeze(0).expand({groups, scaled.size(0), scaled.size(1)}) : scaled;
  for (std::size_t l = 0; l <= last; ++l) {
    const auto w = subset.defined() ? weights_[l].index_select(0, subset) : weights_[l];  // [G, in, out]
    const auto b = subset.defined() ? biases_[l].index_select(0, subset) : biases_[l];    // [G, 1, out]
    h = torch::baddbmm(b, h, w);                                                          // [G, B, out]
    if (l < last) h = nn::activate(h, activation_);
  }
  return {h.slice(-1, 0, d), bound_logvar(h.slice(-1, d, 2 * d))};
}

EnsemblePrediction GaussianEnsemble::forward_scaled(const at::Tensor& scaled) { return forward_members(scaled, {}); }

at::Tensor GaussianEnsemble::model_inputs(const at::Tensor& obs, const at::Tensor& action) const {
  return scale_inputs(torch::cat({obs, action}, -1));
}

EnsemblePrediction GaussianEnsemble::predict_all(const at::Tensor& obs, const at::Tensor& action) {
  const auto x = model_inputs(obs, action);  // [B, in]
  return chunked(x.size(0), config_.inference_chunk, 1, [&](std::int64_t b, std::int64_t e) {
    return forward_members(x.slice(0, b, e), {});
  });
}

EnsemblePrediction GaussianEnsemble::rows_unchunked(const at::Tensor& scaled, const at::Tensor& member) {
  const std::int64_t rows = scaled.size(0), d = output_dim();
  const auto long_opts = member.options().dtype(torch::kLong);
  if (rows == 0) {
    const auto empty = torch::empty({0, d}, scaled.options());
    return {empty, empty};
  }
  // Group the rows by member: the members that occur (G of them) each get a block of
  // `width` rows, the largest group's size rounded up (padded_group_width), padded with zero rows
  // whose outputs are dropped.
  const auto counts = torch::bincount(member, {}, members());  // [E]
  const auto active = counts.nonzero().squeeze(1);            // [G], ascending
  const std::int64_t groups = active.size(0);
  const auto group_of_member = torch::full({members()}, -1, long_opts).index_copy_(0, active, torch::arange(groups, long_opts));
  const auto group = group_of_member.index_select(0, member);  // [B]
  const auto group_counts = counts.index_select(0, active);    // [G]
  const std::int64_t width = padded_group_width(group_counts.max().item<std::int64_t>());
  const auto [sorted, order] = torch::sort(group, /*stable=*/true, 0, false);
  const auto first_of_group = group_counts.cumsum(0) - group_counts;                    // [G]
  const auto rank = torch::arange(rows, long_opts) - first_of_group.index_select(0, sorted);  // within its group
  // slot[b] = where row b sits in the padded [G * width] layout.
  const auto slot = torch::empty_like(order).index_copy_(0, order, sorted * width + rank);
  const auto padded =
      torch::zeros({groups * width, scaled.size(1)}, scaled.options()).index_copy(0, slot, scaled).view({groups, width, -1});
  const auto pred = forward_members(padded, groups == members() ? at::Tensor() : active);
  return {pred.mean.reshape({groups * width, d}).index_select(0, slot),
          pred.logvar.reshape({groups * width, d}).index_select(0, slot)};
}

EnsemblePrediction GaussianEnsemble::predict_rows(const at::Tensor& obs, const at::Tensor& action,
                                                  const at::Tensor& member) {
  const auto x = model_inputs(obs, action);
  return chunked(x.size(0), config_.inference_chunk, 0, [&](std::int64_t b, std::int64_t e) {
    return rows_unchunked(x.slice(0, b, e), member.slice(0, b, e));
  });
}

at::Tensor GaussianEnsemble::draw_elites(std::int64_t rows, at::Generator& gen) const {
  const auto pick = torch::randint(n_elites(), {rows}, gen, elite_index_.options());
  return elite_index_.index_select(0, pick);
}

EnsembleSample GaussianEnsemble::sample_elite_gaussian(const at::Tensor& obs, const at::Tensor& action,
                                                       at::Generator& gen) {
  const auto member = draw_elites(obs.size(0), gen);
  const auto pred = predict_rows(obs, action, member);
  const auto noise = torch::randn({obs.size(0), output_dim()}, gen, pred.mean.options());
  const auto draw = pred.mean + noise * torch::exp(0.5 * pred.logvar);  // [B, 1 + S]
  return {draw.slice(1, 0, 1), obs + draw.slice(1, 1), member};
}

EnsembleSample GaussianEnsemble::random_elite_mean(const at::Tensor& obs, const at::Tensor& action,
                                                   at::Generator& gen) {
  const auto member = draw_elites(obs.size(0), gen);
  const auto mean = predict_rows(obs, action, member).mean;
  return {mean.slice(1, 0, 1), obs + mean.slice(1, 1), member};
}

EnsembleSample GaussianEnsemble::mean_of_elites(const at::Tensor& obs, const at::Tensor& action) {
  const auto x = model_inputs(obs, action);
  const auto mean = chunked(x.size(0), config_.inference_chunk, 0, [&](std::int64_t b, std::int64_t e) {
                      const auto pred = forward_members(x.slice(0, b, e), elite_index_);
                      return EnsemblePrediction{pred.mean.mean(0), pred.logvar};
                    }).mean;  // [B, 1 + S]
  return {mean.slice(1, 0, 1), obs + mean.slice(1, 1), {}};
}

ModelState GaussianEnsemble::step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) {
  auto draw = gen.has_value() ? sample_elite_gaussian(state.obs, action, *gen) : mean_of_elites(state.obs, action);
  return {draw.next_obs, {}, draw.reward};
}

at::Tensor GaussianEnsemble::weight_decay_loss() const {
  at::Tensor total = torch::zeros({}, weights_[0].options());
  for (std::size_t l = 0; l < weights_.size(); ++l)
    total = total + 0.5 * config_.weight_decay[l] * weights_[l].pow(2).sum();
  return total;
}

at::Tensor GaussianEnsemble::training_loss(const at::Tensor& scaled, const at::Tensor& targets) {
  const auto pred = forward_scaled(scaled);
  const auto weighted_sq = (pred.mean - targets).pow(2) * torch::exp(-pred.logvar);
  auto loss = (weighted_sq.mean({1, 2}) + pred.logvar.mean({1, 2})).sum() + weight_decay_loss();
  if (config_.learnable_bounds) loss = loss + 0.01 * (max_logvar_.sum() - min_logvar_.sum());
  return loss;
}

std::int64_t GaussianEnsemble::fused_plans_built() const {
  std::int64_t total = 0;
  for (const auto& f : fused_) total += f->plans_built();
  return total;
}

bool GaussianEnsemble::manual_gradients_supported() const {
  if (activation_ != nn::Activation::silu || config_.learnable_bounds) return false;
  for (std::size_t l = 0; l < weights_.size(); ++l)
    if (!weights_[l].requires_grad() || !biases_[l].requires_grad()) return false;
  return true;
}

std::vector<std::pair<at::Tensor, double>> GaussianEnsemble::weight_decay_terms() const {
  std::vector<std::pair<at::Tensor, double>> terms;
  for (std::size_t l = 0; l < weights_.size(); ++l) terms.emplace_back(weights_[l], config_.weight_decay[l]);
  return terms;
}

at::Tensor GaussianEnsemble::loss_and_gradients(const at::Tensor& scaled, const at::Tensor& targets,
                                                bool weight_decay_left_out) {
  if (!manual_gradients_supported())
    throw Error(ExitCode::failure, "ensemble: manual gradients need SiLU layers, frozen bounds and all layers trained");
  torch::NoGradGuard no_grad;
  const std::size_t last = weights_.size() - 1;
  const std::int64_t d = output_dim();
  // Forward, keeping each layer's input and each hidden layer's pre-activation.
  std::vector<at::Tensor> inputs(last + 1), pre(last);
  at::Tensor h = scaled;  // [E, m, in]
  for (std::size_t l = 0; l <= last; ++l) {
    inputs[l] = h;
    const auto z = torch::baddbmm(biases_[l], h, weights_[l]);  // [E, m, out]
    if (l < last) {
      pre[l] = z;
      h = torch::silu(z);
    } else {
      h = z;
    }
  }
  const auto mean = h.slice(-1, 0, d);
  const auto raw = h.slice(-1, d, 2 * d);
  const auto a = max_logvar_ - raw;
  const auto upper = max_logvar_ - torch::softplus(a);
  const auto b = upper - min_logvar_;
  const auto lv = min_logvar_ + torch::softplus(b);
  const auto inv_var = torch::exp(-lv);
  const auto err = mean - targets;
  const auto weighted_sq = err * err * inv_var;
  const double n = static_cast<double>(mean.size(1) * d);  // the per-member mean's count
  auto loss = (weighted_sq.mean({1, 2}) + lv.mean({1, 2})).sum();
  if (!weight_decay_left_out) loss = loss + weight_decay_loss();
  // Backward: d/dmean = 2 err / var / n; d/dlv = (1 - err^2 / var) / n, through both softplus
  // bounds (d softplus(x)/dx = sigmoid(x)).
  const auto d_mean = err * inv_var * (2.0 / n);
  const auto d_lv = (1.0 - weighted_sq) * (1.0 / n);
  const auto d_raw = d_lv * torch::sigmoid(b) * torch::sigmoid(a);
  at::Tensor dz = torch::cat({d_mean, d_raw}, -1);  // [E, m, 2 d]
  for (std::size_t l = last + 1; l-- > 0;) {
    auto dw = torch::bmm(inputs[l].transpose(1, 2), dz);  // [E, in, out]
    if (!weight_decay_left_out) dw.add_(weights_[l], config_.weight_decay[l]);  // d/dW of wd/2 ||W||^2
    weights_[l].mutable_grad() = dw;
    biases_[l].mutable_grad() = dz.sum(1, /*keepdim=*/true);
    if (l == 0) break;
    const auto dh = torch::bmm(dz, weights_[l].transpose(1, 2));  // [E, m, in_l]
    // silu'(z) = s (1 + z (1 - s)), s = sigmoid(z): ATen's one fused kernel (autograd's own).
    dz = at::silu_backward(dh, pre[l - 1]);
  }
  return loss;
}

at::Tensor GaussianEnsemble::holdout_mse(const at::Tensor& scaled, const at::Tensor& targets, std::int64_t chunk) {
  torch::NoGradGuard no_grad;
  auto total = torch::zeros({members()}, torch::TensorOptions().dtype(torch::kFloat64).device(scaled.device()));
  const std::int64_t rows = scaled.size(0);
  for (std::int64_t b = 0; b < rows; b += chunk) {
    const std::int64_t e = std::min(b + chunk, rows);
    const auto mean = forward_scaled(scaled.slice(0, b, e)).mean;  // [E, n, 1 + S]
    total += (mean - targets.slice(0, b, e).unsqueeze(0)).pow(2).to(torch::kFloat64).sum({1, 2});
  }
  return total / static_cast<double>(rows * output_dim());
}

void GaussianEnsemble::freeze_except_output_layer() {
  for (std::size_t l = 0; l + 1 < weights_.size(); ++l) {
    weights_[l].set_requires_grad(false);
    biases_[l].set_requires_grad(false);
  }
  if (config_.learnable_bounds) {
    max_logvar_.set_requires_grad(false);
    min_logvar_.set_requires_grad(false);
  }
}

}  // namespace ndrl::dynamics
