#include "ndrl/envs/tensor_io.hpp"

#include <torch/torch.h>

namespace ndrl::envs {

at::Tensor obs_row(const Obs& obs) {
  return torch::from_blob(const_cast<float*>(obs.data()), {1, static_cast<std::int64_t>(obs.size())}, torch::kFloat).clone();
}

Action to_action(const at::Tensor& row) {
  const auto a = row.contiguous();
  return {a.data_ptr<float>(), a.data_ptr<float>() + a.numel()};
}

}  // namespace ndrl::envs
