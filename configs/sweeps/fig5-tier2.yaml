# Fig. 5 at 100k steps, tier 2 (issue 25): stochastic swimmer (swimmer-stiff: joint-1 stiffness
# noise std 500, the env's default) with SAC, N-ODE, N-SDE and L-SDE, seeds 0-1, 20 epochs of
# 5,000 counted env steps; everything else at the paper's values (K = 1000, SAC alpha 0.2). The
# paper claims no model-based gain over SAC here (spec §14 item 3). Cells run in the order listed
# (each over seeds 0-1): SAC, N-SDE, N-ODE, L-SDE.
#   ndrl sweep configs/sweeps/fig5-tier2.yaml --out results/sweeps/fig5-tier2 --jobs 2
overrides: {epochs: 20}
grid:
  seed: [0, 1]
cells:
  - {config: configs/mujoco/swimmer/sac.yaml}
  - {config: configs/mujoco/swimmer/sde.yaml}
  - {config: configs/mujoco/swimmer/ode.yaml}
  - {config: configs/mujoco/swimmer/lsde.yaml}
resources: {cpus: 1, mem: 4G, time: "24:00:00", max_parallel: 8}
