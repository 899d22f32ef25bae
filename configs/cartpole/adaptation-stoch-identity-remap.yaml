# adaptation-stoch.yaml with every remap network started at the identity (remap.init: identity:
# the augmented model begins as the source drift) instead of the code's random init. On seed 0
# the random init let the WGAN-GP fit of the SDE-drift remap at L = 2.2 diverge (drift
# validation rollout MSE 9e7, return 18); from the identity the same cell fits to 0.026 and
# returns 500, and over all 15 lengths the SDE-drift-adapted policy stays within 7 of the
# default elsewhere (measured on seed 0; README, policy adaptation).
#   ndrl run configs/cartpole/adaptation-stoch-identity-remap.yaml seed=0 sources_from=RUN_DIR
experiment: cartpole-adaptation
setting: stochastic
seed: 0
remap:
  init: identity
