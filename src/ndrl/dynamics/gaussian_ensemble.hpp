// MBPO-style ensemble of probabilistic MLPs (envs-and-cartpole.md §6, mujoco-pipeline.md §9.1,
// §9.2): each member maps [s; a] to a diagonal Gaussian over [r; Δs], with Δs = s' - s. All
// members run together as batched matrix products (weights [E, in, out]).
//
// Units: the ensemble takes RAW observations and actions and scales its input with its own
// scaler (population statistics of the training split), so the TransitionModel standardizer it
// inherits stays the identity. Targets are raw. Everything that defines the model (weights,
// log-variance bounds, input scaler, elite indices) is a parameter or buffer, so a module
// checkpoint round-trips it exactly.
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/nn/mlp.hpp"

namespace ndrl::dynamics {

struct EnsembleConfig {
  int members = 7;
  int elites = 5;
  std::vector<int> hidden{200, 200, 200, 200};
  nn::Activation activation = nn::Activation::silu;  // swish
  double max_logvar = 0.5;          // soft bounds of every output's log-variance
  double min_logvar = -10.0;
  // The reference freezes the bounds (a quirk); the original MBPO learns them and adds
  // 0.01 * (sum max - sum min) to the loss.
  bool learnable_bounds = false;
  // The reference intends weights truncated at 2 sigma but its truncation has no effect.
  bool truncated_init = false;
  // L2 coefficient per layer (weights only, loss += lambda_l * ||W_l||^2 / 2); one per layer.
  std::vector<double> weight_decay{2.5e-5, 5e-5, 7.5e-5, 7.5e-5, 1e-4};
  // Rows per forward pass at inference (0 = all at once); performance only, the results agree
  // to float rounding. bench/ensemble_bench.cpp: 100,000 rows at once run ~4x slower than in
  // chunks of 2k-8k rows.
  int inference_chunk = 8192;

  template <class V>
  void fields(V& v) {
    v("members", members);
    v("elites", elites);
    v("hidden", hidden);
    v("activation", activation);
    v("max_logvar", max_logvar);
    v("min_logvar", min_logvar);
    v("learnable_bounds", learnable_bounds);
    v("truncated_init", truncated_init);
    v("weight_decay", weight_decay);
    v("inference_chunk", inference_chunk);
  }
  void validate(const std::string& prefix) const;
};

// Means and soft-bounded log-variances of [r, Δs]: [E, B, 1 + S] for all members, or
// [B, 1 + S] for one member per row.
struct EnsemblePrediction {
  at::Tensor mean;
  at::Tensor logvar;
};

struct EnsembleSample {
  at::Tensor reward;    // [B, 1]
  at::Tensor next_obs;  // [B, S] = s + Δs
  at::Tensor member;    // [B] int64: the member behind each row (undefined for the elite average)
};

// Rows as the ensemble sees them: inputs [N, S + A] = [s; a] and raw targets [N, 1 + S] =
// [r; s' - s].
struct EnsembleData {
  at::Tensor inputs;
  at::Tensor targets;
  std::int64_t size() const { return inputs.defined() ? inputs.size(0) : 0; }
  EnsembleData index(const at::Tensor& rows) const;  // rows [n] int64
};
// obs [N, S], action [N, A], reward [N] or [N, 1], next_obs [N, S].
EnsembleData make_ensemble_data(const at::Tensor& obs, const at::Tensor& action, const at::Tensor& reward,
                                const at::Tensor& next_obs);

// The rows per member block of predict_rows: the largest group's row count rounded up to a
// power of two up to 32 and to a multiple of 32 beyond. The fused layers build one oneDNN
// primitive per batch size, and the largest group's size changes with nearly every random draw
// (MBPO's rollouts draw one elite per row), so without this every call would build its primitives
// anew (bench_ensemble BM_SampleElite).
std::int64_t padded_group_width(std::int64_t rows);

class GaussianEnsemble : public TransitionModel {
 public:
  // Weights are drawn from `gen` (see reset_parameters).
  GaussianEnsemble(ModelDims dims, const EnsembleConfig& config, at::Generator& gen);
  std::string kind() const override { return "ens"; }
  bool stochastic() const override { return true; }
  bool predicts_reward() const override { return true; }

  const EnsembleConfig& config() const { return config_; }
  int members() const { return config_.members; }
  int n_elites() const { return config_.elites; }
  int input_dim() const { return dims().obs_dim + dims().act_dim; }
  int output_dim() const { return 1 + dims().obs_dim; }
  int n_layers() const { return static_cast<int>(weights_.size()); }

  // Weights ~ N(0, (1 / (2 sqrt(fan_in)))^2) (resampled beyond 2 sigma when truncated_init),
  // biases 0.
  void reset_parameters(at::Generator& gen);

  // Input scaler: population mean and std (ddof 0) of `inputs` [N, S + A]; a std below 1e-12
  // becomes 1.
  void fit_input_scaler(const at::Tensor& inputs);
  at::Tensor scale_inputs(const at::Tensor& inputs) const;  // (x - mean) / std
  const at::Tensor& input_mean() const { return input_mean_; }
  const at::Tensor& input_std() const { return input_std_; }

  std::vector<std::int64_t> elites() const;
  void set_elites(const std::vector<std::int64_t>& members);
  const at::Tensor& elite_index() const { return elite_index_; }  // [elites] int64

  // All members on scaled inputs [E, B, in] (one batch per member) or [B, in] (shared).
  EnsemblePrediction forward_scaled(const at::Tensor& scaled);
  // All members on raw (obs [B, S], action [B, A]): [E, B, 1 + S].
  EnsemblePrediction predict_all(const at::Tensor& obs, const at::Tensor& action);
  // Row b through member[b] only ([B] int64 in [0, E)): [B, 1 + S]. The rows are grouped by
  // member and the groups run as one batched product, so the cost is that of B rows, not E * B.
  EnsemblePrediction predict_rows(const at::Tensor& obs, const at::Tensor& action, const at::Tensor& member);

  // MBPO rollouts: per row one elite drawn uniformly, then (r, Δs) drawn from its Gaussian.
  // Draws from `gen`: the elite choices [B], then the standard normals [B, 1 + S].
  EnsembleSample sample_elite_gaussian(const at::Tensor& obs, const at::Tensor& action, at::Generator& gen);
  // CartPole's non-differentiable det_trans form: per row the mean of a uniformly drawn elite.
  EnsembleSample random_elite_mean(const at::Tensor& obs, const at::Tensor& action, at::Generator& gen);
  // The differentiable det_trans form (the adapted target model): the average of the elites'
  // means.
  EnsembleSample mean_of_elites(const at::Tensor& obs, const at::Tensor& action);

  // With `gen`: sample_elite_gaussian; without: mean_of_elites.
  ModelState step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) override;

  // The soft bounds: lv = max - softplus(max - raw); lv = min + softplus(lv - min).
  at::Tensor bound_logvar(const at::Tensor& raw) const;
  // Training loss on scaled inputs [E, B, in] and targets [E, B, 1 + S]: per member the mean
  // over batch and dims of (mu - y)^2 exp(-lv) plus the mean of lv, summed over members, plus
  // the weight decay (and the bound term when the bounds are learnable).
  at::Tensor training_loss(const at::Tensor& scaled, const at::Tensor& targets);
  // The same loss and its gradient without autograd: the backward pass written out as batched
  // products (the products and element-wise work of autograd's, without its graph). Sets every
  // parameter's .grad to its gradient and returns the loss (a scalar). For SiLU hidden layers,
  // frozen log-variance bounds and every parameter trained (manual_gradients_supported()); the
  // gradients agree with autograd's to float rounding, not bit for bit. With
  // `weight_decay_left_out` the weight decay is in neither the gradients nor the loss: the caller
  // takes it in its optimizer step (weight_decay_terms(); train::fused_adam_step's ParamDecay).
  at::Tensor loss_and_gradients(const at::Tensor& scaled, const at::Tensor& targets,
                                bool weight_decay_left_out = false);
  bool manual_gradients_supported() const;
  at::Tensor weight_decay_loss() const;
  // Each layer's weights with its decay coefficient: the loss term wd/2 ||W||^2 of weight_decay_loss().
  std::vector<std::pair<at::Tensor, double>> weight_decay_terms() const;
  // Per-member MSE of the means alone, averaged over rows and all 1 + S dims, on scaled inputs
  // [N, in] and targets [N, 1 + S], in chunks of `chunk` rows, without gradients: [E] double.
  at::Tensor holdout_mse(const at::Tensor& scaled, const at::Tensor& targets, std::int64_t chunk = 8192);

  // CartPole adaptation (envs-and-cartpole.md §9.2): only the output layer (weights and
  // biases, all members) keeps training.
  void freeze_except_output_layer();

  // How many batch-size plans the members' fused layers have built so far (tests).
  std::int64_t fused_plans_built() const;

  const std::vector<at::Tensor>& weights() const { return weights_; }  // [E, in_l, out_l]
  const std::vector<at::Tensor>& biases() const { return biases_; }    // [E, 1, out_l]
  const at::Tensor& max_logvar() const { return max_logvar_; }         // [1, 1 + S]
  const at::Tensor& min_logvar() const { return min_logvar_; }

 private:
  // Hidden layers and output layer on scaled inputs [G, B, in] with the weights of members
  // `subset` ([G] int64; undefined = all members).
  EnsemblePrediction forward_members(const at::Tensor& scaled, const at::Tensor& subset);
  at::Tensor model_inputs(const at::Tensor& obs, const at::Tensor& action) const;
  EnsemblePrediction rows_unchunked(const at::Tensor& scaled, const at::Tensor& member);
  at::Tensor draw_elites(std::int64_t rows, at::Generator& gen) const;

  EnsembleConfig config_;
  nn::Activation activation_;
  std::vector<at::Tensor> weights_, biases_;
  at::Tensor max_logvar_, min_logvar_;
  at::Tensor input_mean_, input_std_;  // [S + A]
  at::Tensor elite_index_;             // [elites] int64
  // Without gradients: each member's layers as one fused net (nn/fused.hpp), one per member.
  std::vector<std::shared_ptr<nn::FusedMlp>> fused_;
};

}  // namespace ndrl::dynamics
