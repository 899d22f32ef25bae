// One pass of Adam over each parameter: the update of torch::optim::Adam (no amsgrad), each
// element read and written once instead of LibTorch's eight element-wise kernels a parameter.
// It works on the optimizer's own state (step, exp_avg, exp_avg_sq, created as Adam::step
// creates them), so checkpoints, resumes and later Adam::step calls see the same state either
// way. The arithmetic is Adam's with fused multiply-adds, so it agrees with Adam::step to float
// rounding, not bit for bit. CPUs without AVX-512, and parameters that are not contiguous float32
// CPU tensors, take Adam::step itself.
#pragma once

#include <torch/optim/adam.h>

#include <cstdint>

namespace ndrl::train {

// Whether fused_adam_step runs the one-pass kernel on this CPU (AVX-512F).
bool fused_adam_supported();

// Applies one Adam step to every parameter of `optimizer` that has a gradient.
void fused_adam_step(torch::optim::Adam& optimizer);

// The kernel on raw arrays, for tests: p, m, v updated in place from g (n elements); `step` is
// the step count after this update (1 for the first). Throws when !fused_adam_supported().
void fused_adam_kernel(float* p, const float* g, float* m, float* v, std::int64_t n, std::int64_t step,
                       const torch::optim::AdamOptions& options);

}  // namespace ndrl::train
