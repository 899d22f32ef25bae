// What the two SDE models share (the N-SDE and the L-SDE, mujoco-pipeline.md §3.4, §3.6): a
// generator part that the WGAN-GP trains on top of a frozen drift model (the diffusion, and a
// projection or an emission), and the clip range of the observations they emit.
#pragma once

#include <ATen/core/Generator.h>
#include <torch/nn/module.h>

#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "ndrl/dynamics/transition_model.hpp"

namespace ndrl::dynamics {

// The SDE models' Brownian motion: scalar, one per sample shared by every dimension; diagonal,
// one per dimension.
enum class SdeNoise { scalar, diagonal };
inline constexpr std::array<std::pair<SdeNoise, const char*>, 2> enum_names(SdeNoise) {
  return {{{SdeNoise::scalar, "scalar"}, {SdeNoise::diagonal, "diagonal"}}};
}

class SdeModel : public TransitionModel {
 public:
  bool stochastic() const override { return true; }

  // Sets the clip range [S] (from the normalised training windows); +-inf (no clamp) until set.
  void set_clip_bounds(const at::Tensor& low, const at::Tensor& high);
  // The parameters the GAN trains: every generator part's, in the order the parts were added.
  std::vector<at::Tensor> generator_parameters();
  // Default (PyTorch) initialisation of each generator part from `gen`, in that order; the
  // drift keeps its weights.
  void init_generator(at::Generator& gen);

 protected:
  explicit SdeModel(ModelDims dims);
  // The buffers clip_low and clip_high [S], +-inf: called once by the model's constructor.
  void register_clip_bounds();
  void add_generator_part(std::shared_ptr<torch::nn::Module> part);
  // s clamped to the clip range.
  at::Tensor clip(const at::Tensor& s) const;

 private:
  std::vector<std::shared_ptr<torch::nn::Module>> generator_parts_;
  at::Tensor clip_low_, clip_high_;
};

}  // namespace ndrl::dynamics
