name: fig5-tier2
base: ""
overrides: {epochs: 20}
grid:
  seed: [0, 1]
cells: [{config: configs/sac.yaml}, {config: configs/sde.yaml}, {config: configs/ode.yaml}, {config: configs/lsde.yaml}]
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
