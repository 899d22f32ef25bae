# The paper's policy-in-model experiment (Fig. 3c) at its full budget: SAC (alpha 0.3, 501
# episodes of at most 500 steps) inside the N-ODE, the N-SDE and the Gaussian ensemble, and the
# model-free oracle in the real stochastic CartPole; 1,000 real-env evaluation episodes each.
# Run 4+ seeds and plot them together:
#   for s in 0 1 2 3; do ndrl run configs/cartpole/policy-in-model.yaml seed=$s; done
#   ndrl plot runs/policy-in-model-{0,1,2,3}
# models_from=runs/transition-0 reuses the models of a cartpole-transition run of the same seed.
experiment: cartpole-policy-in-model
env: stoch-cartpole
seed: 0
