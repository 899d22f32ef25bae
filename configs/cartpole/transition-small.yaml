# A small-budget cartpole-transition that finishes in a few minutes on 2 cores (the README's
# quick start): fewer windows and updates than the paper, same models and protocol.
experiment: cartpole-transition
env: stoch-cartpole
seed: 0
data:
  train_windows: 5120
  val_windows: 1280
  gan_windows: 10240
  ensemble_transitions: 25600
ode_fit:
  max_epochs: 60
  val_every: 10
wgan:
  iterations: 1500
ens_fit:
  max_epochs: 30
