# MPC over an N-SDE (WGAN-GP diffusion) on swimmer-stiff: 100 epochs of 5,000 env steps after a 1,500 + 1,000-step random warm-up;
# SAC alpha 0.2, K = 1000, H = 10; 25 evaluation episodes every epoch (mujoco-pipeline.md).
#   ndrl run configs/mujoco/swimmer/sde.yaml seed=0
experiment: mujoco-planning
method: sde
env: {name: swimmer-stiff}
seed: 0
