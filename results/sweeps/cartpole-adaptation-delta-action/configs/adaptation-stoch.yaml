# The paper's stochastic adaptation experiment (Fig. 4b) at its full budget: source and target
# CartPole with force 10 and cart-force noise std 2 (the consistent choice of spec D3), target
# pole lengths 1.0, 1.2, ..., 3.8, and the SDE-drift-adapted policy (remap trained by WGAN-GP)
# beside the ODE- and ensemble-adapted ones.
#   for s in 0 1 2 3; do ndrl run configs/cartpole/adaptation-stoch.yaml seed=$s; done
experiment: cartpole-adaptation
setting: stochastic
seed: 0
