name: fig5-tier1
base: ""
overrides: {epochs: 20}
grid:
  seed: [0, 1, 2]
cells: [{config: configs/hopper/sac.yaml, env.fluid_density: 1}, {config: configs/hopper/sde.yaml, env.fluid_density: 1}, {config: configs/hopper/ode.yaml, env.fluid_density: 1}, {config: configs/hopper/lsde.yaml, env.fluid_density: 1}, {config: configs/walker2d/sac.yaml}, {config: configs/walker2d/sde.yaml}, {config: configs/walker2d/ode.yaml}, {config: configs/walker2d/lsde.yaml}]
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
