name: cartpole-policy-in-model
base: configs/policy-in-model.yaml
overrides:
  {}
grid:
  seed: [0, 1, 2, 3]
cells: []
resources:
  cpus: 1
  mem: 4G
  time: 24:00:00
  partition: ""
  gpus: 0
  max_parallel: 8
aggregate:
  bootstrap_resamples: 2000
  confidence: 0.95
  seed: 0
