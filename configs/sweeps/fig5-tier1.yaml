# Fig. 5 at 100k steps, tier 1 (issue 25): stochastic hopper (fluid density 1, spec D1) and
# walker2d with SAC, N-ODE, N-SDE and L-SDE, seeds 0-2, 20 epochs of 5,000 counted env steps;
# everything else at the paper's values. Cells run in the order listed (each over seeds 0-2):
# all of hopper first (SAC, N-SDE, N-ODE, L-SDE), then walker2d.
#   ndrl sweep configs/sweeps/fig5-tier1.yaml --out results/sweeps/fig5-tier1 --jobs 2
overrides: {epochs: 20}
grid:
  seed: [0, 1, 2]
cells:
  - {config: configs/mujoco/hopper/sac.yaml, env.fluid_density: 1}
  - {config: configs/mujoco/hopper/sde.yaml, env.fluid_density: 1}
  - {config: configs/mujoco/hopper/ode.yaml, env.fluid_density: 1}
  - {config: configs/mujoco/hopper/lsde.yaml, env.fluid_density: 1}
  - {config: configs/mujoco/walker2d/sac.yaml}
  - {config: configs/mujoco/walker2d/sde.yaml}
  - {config: configs/mujoco/walker2d/ode.yaml}
  - {config: configs/mujoco/walker2d/lsde.yaml}
resources: {cpus: 1, mem: 4G, time: "24:00:00", max_parallel: 8}
