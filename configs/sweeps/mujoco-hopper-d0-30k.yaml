# The issue-6 report's density-0 runs: hopper-gauss-wind with the code's default fluid density 0
# (the wind has no effect, spec D1), SAC and N-SDE, one seed, 30k counted env steps (6 epochs);
# against the density-1 curves of mujoco-hopper-30k.yaml. Extend `epochs` to continue them.
#   ndrl sweep configs/sweeps/mujoco-hopper-d0-30k.yaml --jobs 1
overrides: {epochs: 6, env.fluid_density: 0}
grid:
  config:
    - configs/mujoco/hopper/sac.yaml
    - configs/mujoco/hopper/sde.yaml
  seed: [0]
resources: {cpus: 1, mem: 4G, time: "24:00:00", max_parallel: 8}
