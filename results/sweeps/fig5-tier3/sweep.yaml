name: fig5-tier3
base: ""
overrides: {epochs: 20, env.fluid_density: 1}
grid:
  seed: [0, 1]
cells: [{config: configs/hopper-no-pos/sac.yaml}, {config: configs/hopper-no-pos/sde.yaml}, {config: configs/hopper-no-pos/lsde.yaml}, {config: configs/hopper-no-pos/mbpo.yaml, mbpo: {horizon_min_epoch: 4, horizon_max_epoch: 20, max_horizon: 15}, ens_fit: {manual_gradients: true}}, {config: configs/hopper-no-vel/sac.yaml}, {config: configs/hopper-no-vel/sde.yaml}, {config: configs/hopper-no-vel/lsde.yaml}, {config: configs/hopper-no-vel/mbpo.yaml, mbpo: {horizon_min_epoch: 4, horizon_max_epoch: 20, max_horizon: 15}, ens_fit: {manual_gradients: true}}]
resources:
  cpus: 1
  mem: 8G
  time: 24:00:00
  partition: ""
  gpus: 0
  max_parallel: 8
aggregate:
  bootstrap_resamples: 2000
  confidence: 0.95
  seed: 0
