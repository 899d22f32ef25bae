# Fig. 5 at 100k steps, tier 3 (issue 25): the stochastic hopper POMDPs (fluid density 1, spec
# D1), hopper without positions (hopper-no-pos) and without velocities (hopper-no-vel), with SAC,
# N-SDE, L-SDE and MBPO, seeds 0-1, 20 epochs of 5,000 counted env steps; everything else at the
# paper's values. The paper claims L-SDE is best and MBPO fails completely here (spec §14 items 4
# and 5). Cells run in the order listed (each over seeds 0-1): hopper-no-pos first, then
# hopper-no-vel.
#
# MBPO's rollout horizon: the paper uses its capped linear schedule in every hopper setting
# (Table 3, "Hopper" column: h(i) = min(max(1 + 0.175 (i - 20), 1), 15) over 100 epochs, i.e.
# mbpo.horizon_min_epoch 20, horizon_max_epoch 100, max_horizon 15; spec §9.2). Taken literally,
# 20 epochs would never leave horizon 1, so the schedule is scaled in time by 20/100 and kept in
# height: horizon_min_epoch 4, horizon_max_epoch 20, max_horizon 15, i.e.
# h(i) = int(min(max(1 + 0.875 (i - 4), 1), 15)): 1 in epochs 0-5, then 2, 3, 4, 5, 6, 7, 8, 8, 9,
# 10, 11, 12, 13, 14 in epochs 6-19. Like the paper's, it starts growing after a fifth of the run
# and ends at 14 (the paper's int(14.825) at epoch 99). At horizon 14 the model pool holds up to
# 14 x 2,000,000 transitions (about 3 GB of float32 for hopper, twice that while it is resized),
# hence mem 8G per cell.
#
# MBPO's ensemble takes each batch's gradient from the backward pass written out and Adam's
# update in one pass (ens_fit.manual_gradients: true; GaussianEnsemble::loss_and_gradients,
# train::fused_adam_step): the same loss, gradient and update as autograd's and
# torch::optim::Adam's to float rounding, about 0.75 of their CPU time a training step at batch
# 128 (README, "Performance"), and the refits are most of MBPO's cost.
#   ndrl sweep configs/sweeps/fig5-tier3.yaml --out results/sweeps/fig5-tier3 --jobs 2
overrides: {epochs: 20, env.fluid_density: 1}
grid:
  seed: [0, 1]
cells:
  - {config: configs/mujoco/hopper-no-pos/sac.yaml}
  - {config: configs/mujoco/hopper-no-pos/sde.yaml}
  - {config: configs/mujoco/hopper-no-pos/lsde.yaml}
  - {config: configs/mujoco/hopper-no-pos/mbpo.yaml, mbpo: {horizon_min_epoch: 4, horizon_max_epoch: 20, max_horizon: 15}, ens_fit: {manual_gradients: true}}
  - {config: configs/mujoco/hopper-no-vel/sac.yaml}
  - {config: configs/mujoco/hopper-no-vel/sde.yaml}
  - {config: configs/mujoco/hopper-no-vel/lsde.yaml}
  - {config: configs/mujoco/hopper-no-vel/mbpo.yaml, mbpo: {horizon_min_epoch: 4, horizon_max_epoch: 20, max_horizon: 15}, ens_fit: {manual_gradients: true}}
resources: {cpus: 1, mem: 8G, time: "24:00:00", max_parallel: 8}
