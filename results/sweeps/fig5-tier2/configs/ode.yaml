# MPC over an N-ODE on swimmer-stiff: 100 epochs of 5,000 env steps after a 1,500 + 1,000-step random warm-up;
# SAC alpha 0.2, K = 1000, H = 10; 25 evaluation episodes every epoch (mujoco-pipeline.md).
#   ndrl run configs/mujoco/swimmer/ode.yaml seed=0
experiment: mujoco-planning
method: ode
env: {name: swimmer-stiff}
seed: 0
