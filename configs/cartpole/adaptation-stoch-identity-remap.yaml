# adaptation-stoch.yaml with every remap network started at the identity (remap.init: identity:
# the augmented model begins as the source drift) instead of the code's random init. On seed 0
# the random init let the WGAN-GP fit of the SDE-drift remap at L = 2.2 diverge (drift
# validation rollout MSE 9e7, return 18); from the identity the same cell fits to 0.026 and
# returns 500.
#   ndrl run configs/cartpole/adaptation-stoch-identity-remap.yaml seed=0 sources_from=RUN_DIR
experiment: cartpole-adaptation
setting: stochastic
seed: 0
remap:
  init: identity
