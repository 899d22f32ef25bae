# The authors' code as it runs (spec D3): the stochastic adaptation reuses the source policy and
# models that cartp.py trains on force 20, noise std 12, while the target envs have force 10,
# noise std 2. Everything else as adaptation-stoch.yaml.
experiment: cartpole-adaptation
setting: stochastic
env: stoch-cartpole
seed: 0
