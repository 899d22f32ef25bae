# model-free SAC (the code's mf) on hopper-gauss-wind-no-vel: 100 epochs of 5,000 env steps after a 1,500 + 1,000-step random warm-up;
# SAC alpha 0.25; 25 evaluation episodes every epoch (mujoco-pipeline.md).
# The code's hopper wind has no effect (fluid density 0, spec D1); env.fluid_density=1 makes it act.
#   ndrl run configs/mujoco/hopper-no-vel/sac.yaml seed=0
experiment: mujoco-planning
method: sac
env: {name: hopper-gauss-wind-no-vel}
seed: 0
