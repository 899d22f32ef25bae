# model-free SAC (the code's mf) on swimmer-stiff: 100 epochs of 5,000 env steps after a 1,500 + 1,000-step random warm-up;
# SAC alpha 0.2; 25 evaluation episodes every epoch (mujoco-pipeline.md).
#   ndrl run configs/mujoco/swimmer/sac.yaml seed=0
experiment: mujoco-planning
method: sac
env: {name: swimmer-stiff}
seed: 0
