# The issue-6 report's hopper runs: stochastic hopper (fluid density 1) with SAC, N-ODE, N-SDE and
# L-SDE over 2 seeds at 30k counted env steps (6 epochs); extend `epochs` to continue them.
#   ndrl sweep configs/sweeps/mujoco-hopper-30k.yaml --jobs 2
overrides: {epochs: 6, env.fluid_density: 1}
grid:
  config:
    - configs/mujoco/hopper/sac.yaml
    - configs/mujoco/hopper/ode.yaml
    - configs/mujoco/hopper/sde.yaml
    - configs/mujoco/hopper/lsde.yaml
  seed: [0, 1]
resources: {cpus: 1, mem: 4G, time: "24:00:00", max_parallel: 8}
