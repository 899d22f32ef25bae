# A small-budget cartpole-policy-in-model: smaller models' data and SAC budgets than the paper.
experiment: cartpole-policy-in-model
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
loop:
  n_episodes: 100
  final_eval_episodes: 200
