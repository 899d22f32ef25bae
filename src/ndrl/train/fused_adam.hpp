// One pass of Adam over each parameter: the update of torch::optim::Adam (no amsgrad), each
// element read and written once instead of LibTorch's eight element-wise kernels a parameter.
// It works on the optimizer's own state (step, exp_avg, exp_avg_sq, created as Adam::step
// creates them), so checkpoints, resumes and later Adam::step calls see the same state either
// way. A parameter may also bring its own L2 penalty (ParamDecay), applied and valued in the same
// pass. The arithmetic is Adam's with fused multiply-adds, so it agrees with Adam::step to float
// rounding, not bit for bit. CPUs without AVX-512, and parameters that are not contiguous float32
// CPU tensors, take Adam::step itself.
#pragma once

#include <torch/optim/adam.h>

#include <cstdint>
#include <vector>

namespace ndrl::train {

// Whether fused_adam_step runs the one-pass kernel on this CPU (AVX-512F).
bool fused_adam_supported();

// A parameter's own L2 penalty wd/2 ||p||^2, taken in the same pass: its gradient wd p is added
// to the parameter's gradient before the update (as AdamOptions::weight_decay adds its own), and
// ||p||^2 before the update comes back, so the penalty's value costs no pass of its own.
struct ParamDecay {
  at::Tensor param;
  double weight_decay = 0.0;
};

// Applies one Adam step to every parameter of `optimizer` that has a gradient; the parameters
// in `decay` first take their penalty's gradient. Returns, per entry of `decay`, the parameter's
// sum of squares before the update (double accumulation). Each entry must be one of the
// optimizer's parameters, with a gradient.
std::vector<double> fused_adam_step(torch::optim::Adam& optimizer, const std::vector<ParamDecay>& decay = {});

// The kernel on raw arrays, for tests: p, m, v updated in place from g (n elements), with
// `extra_decay` added to the options' weight decay; `step` is the step count after this update
// (1 for the first). Returns sum(p^2) before the update. Throws when !fused_adam_supported().
double fused_adam_kernel(float* p, const float* g, float* m, float* v, std::int64_t n, std::int64_t step,
                         const torch::optim::AdamOptions& options, double extra_decay = 0.0);

}  // namespace ndrl::train
