# MBPO on hopper-gauss-wind-no-pos as the authors' code runs it (mujoco-pipeline.md §9): 7-member Gaussian
# ensemble (5 elites) refit every 250 steps, 100,000 one-step rollouts per refit (horizon 1),
# 20 SAC updates per step on 5% real data, alpha 0.2, 5,000 exploration steps.
# The code's hopper wind has no effect (fluid density 0, spec D1); env.fluid_density=1 makes it act.
#   ndrl run configs/mujoco/hopper-no-pos/mbpo.yaml seed=0
experiment: mujoco-planning
method: mbpo
env: {name: hopper-gauss-wind-no-pos}
seed: 0
