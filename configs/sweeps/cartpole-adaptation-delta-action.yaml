# The stochastic adaptation grid again with the code's `inverse.delta_action=true` (the inverse
# model outputs a_src + 2 tanh(.), spec §9), to measure whether that switch removes the
# stuck-inverse failures of the default (README, "Policy adaptation") at no cost elsewhere.
# Each seed reuses the source models and policy of the committed default sweep's cell, so the
# two sweeps differ only in the switch; the data-efficiency check does not depend on it.
#   ndrl sweep configs/sweeps/cartpole-adaptation-delta-action.yaml \
#     --out results/sweeps/cartpole-adaptation-delta-action
base: configs/cartpole/adaptation-stoch.yaml
overrides:
  inverse: {delta_action: true}
  data_efficiency: {enabled: false}
  policies: [ode, sde, ens]
cells:
  - {seed: 0, sources_from: results/sweeps/cartpole-adaptation/cells/004-config-adaptation-stoch_seed-0}
  - {seed: 1, sources_from: results/sweeps/cartpole-adaptation/cells/005-config-adaptation-stoch_seed-1}
  - {seed: 2, sources_from: results/sweeps/cartpole-adaptation/cells/006-config-adaptation-stoch_seed-2}
  - {seed: 3, sources_from: results/sweeps/cartpole-adaptation/cells/007-config-adaptation-stoch_seed-3}
resources: {cpus: 1, mem: 4G, time: "12:00:00", max_parallel: 8}
