// Multi-layer perceptrons for every network of the paper: drift, diffusion, critic, inverse
// model, SAC actor and critics, ensemble members (batched separately in dynamics/).
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ndrl::nn {

class FusedMlp;

enum class Activation { none, relu, leaky_relu, tanh, silu };
// leaky_relu has slope 0.2 (the paper's); silu is swish.
inline constexpr std::array<std::pair<Activation, const char*>, 5> enum_names(Activation) {
  return {{{Activation::none, "none"},
           {Activation::relu, "relu"},
           {Activation::leaky_relu, "leaky_relu"},
           {Activation::tanh, "tanh"},
           {Activation::silu, "silu"}}};
}
Activation parse_activation(const std::string& name, const std::string& field);
const char* activation_name(Activation a);

struct MlpSpec {
  int in = 0;
  int out = 0;
  std::vector<int> hidden;  // widths of the hidden layers
  Activation activation = Activation::leaky_relu;
  bool layer_norm = false;  // LayerNorm after each hidden Linear, before the activation
  Activation output_activation = Activation::none;

  // The authors' MLP(in, out, width, n_hidden, tanh_out): n_hidden layers of `width`.
  static MlpSpec uniform(int in, int out, int width, int n_hidden, Activation act,
                         Activation out_act = Activation::none);
};

// Applies an activation; in place when no gradient is being recorded for x (planning,
// evaluation), out of place otherwise.
torch::Tensor activate(torch::Tensor x, Activation a);

class MlpImpl : public torch::nn::Module {
 public:
  explicit MlpImpl(MlpSpec spec);
  torch::Tensor forward(torch::Tensor x);
  const MlpSpec& spec() const { return spec_; }
  std::vector<torch::nn::Linear>& layers() { return layers_; }

 private:
  // Without gradients, a tanh MLP runs as a sigmoid MLP with folded weights:
  // tanh(h) = 2 sigmoid(2h) - 1, the 2 folded into the layer before, the "2 s - 1" into the
  // layer after (W (2 s - 1) + b = 2W s + (b - W 1)). One in-place sigmoid per hidden layer
  // instead of four passes. The folded weights are rebuilt whenever a weight differs from the
  // copy they were folded from (compared bytewise: optimizers step through .data(), which
  // leaves the parameters' version counters alone).
  bool fold_tanh() const;
  const std::vector<std::pair<torch::Tensor, torch::Tensor>>& folded();
  torch::Tensor forward_folded(torch::Tensor x);

  // Without gradients on the oneDNN backend: every layer one fused primitive (nn/fused.hpp).
  bool use_fused(const torch::Tensor& x) const;
  torch::Tensor forward_fused(const torch::Tensor& x);

  MlpSpec spec_;
  std::shared_ptr<FusedMlp> fused_;
  std::vector<torch::nn::Linear> layers_;
  std::vector<torch::nn::LayerNorm> norms_;
  std::vector<std::pair<torch::Tensor, torch::Tensor>> folded_;  // (W^T, b) per layer
  std::vector<torch::Tensor> folded_from_;  // copies of the weights and biases folded
};
TORCH_MODULE(Mlp);

// Number of trainable parameters of a module.
std::int64_t count_parameters(const torch::nn::Module& module);

}  // namespace ndrl::nn
