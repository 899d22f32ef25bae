name: cartpole-adaptation-delta-action
base: configs/adaptation-stoch.yaml
overrides:
  inverse: {delta_action: true}
  data_efficiency: {enabled: false}
  policies: [ode, sde, ens]
grid:
  {}
cells: [{seed: 0, sources_from: results/sweeps/cartpole-adaptation/cells/004-config-adaptation-stoch_seed-0}, {seed: 1, sources_from: results/sweeps/cartpole-adaptation/cells/005-config-adaptation-stoch_seed-1}, {seed: 2, sources_from: results/sweeps/cartpole-adaptation/cells/006-config-adaptation-stoch_seed-2}, {seed: 3, sources_from: results/sweeps/cartpole-adaptation/cells/007-config-adaptation-stoch_seed-3}]
resources:
  cpus: 1
  mem: 4G
  time: 12:00:00
  partition: ""
  gpus: 0
  max_parallel: 8
aggregate:
  bootstrap_resamples: 2000
  confidence: 0.95
  seed: 0
