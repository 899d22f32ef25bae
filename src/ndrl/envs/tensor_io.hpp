// Between an env's vectors and LibTorch: an observation as a [1, S] row, a policy's [1, A] (or
// [A]) output as an env action.
#pragma once

#include <ATen/core/Tensor.h>

#include "ndrl/envs/env.hpp"

namespace ndrl::envs {

// [1, S] float32, a copy of `obs`.
at::Tensor obs_row(const Obs& obs);
// The tensor's values in order (any shape, any strides).
Action to_action(const at::Tensor& row);

}  // namespace ndrl::envs
