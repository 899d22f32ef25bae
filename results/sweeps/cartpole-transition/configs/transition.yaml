# The paper's transition-modelling experiment (Fig. 3a-b, Appendix A) at its full budget:
# N-ODE (500 epochs x 100 batches) and N-SDE (8000 WGAN-GP iterations) on the stochastic
# CartPole (force 20, noise std 12), compared with 200 real windows.
#   ndrl run configs/cartpole/transition.yaml seed=0
experiment: cartpole-transition
env: stoch-cartpole
seed: 0
