# The issue-6 report's partially observed runs: hopper without positions (hopper-gauss-wind-no-pos)
# at fluid density 1 (the stochasticity the paper describes), L-SDE and MBPO, one seed, 30k
# counted env steps (6 epochs). Extend `epochs` to continue them.
#   ndrl sweep configs/sweeps/mujoco-hopper-no-pos-30k.yaml --jobs 1
overrides: {epochs: 6, env.fluid_density: 1}
grid:
  config:
    - configs/mujoco/hopper-no-pos/lsde.yaml
    - configs/mujoco/hopper-no-pos/mbpo.yaml
  seed: [0]
resources: {cpus: 1, mem: 4G, time: "24:00:00", max_parallel: 8}
