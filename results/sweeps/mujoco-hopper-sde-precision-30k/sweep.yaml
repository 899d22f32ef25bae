name: mujoco-hopper-sde-precision-30k
base: configs/sde.yaml
overrides: {epochs: 6, env.fluid_density: 1, planning.compare_f32: true}
grid:
  planning.precision: [f32, bf16]
  seed: [0, 1]
cells: []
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
