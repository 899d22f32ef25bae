experiment: cartpole-policy-in-model
env: stoch-cartpole
env_options:
  {}
model: sde
protocol: cartpole
seed: 3
max_updates: 0
data:
  window: 20
  train_windows: 25600
  val_windows: 12800
  gan_windows: 60000
  warmup_train_steps: 1500
  warmup_val_steps: 1000
  ensemble_transitions: 512000
ode:
  width: 100
  n_hidden: 4
  activation: leaky_relu
  solver: euler
  substeps: 1
ode_optim:
  lr: 8e-04
  weight_decay: 0.0
ode_fit:
  max_updates: 0
  batch: 256
  max_epochs: 500
  val_every: 50
  early_stopping: false
  restore_best: false
sde:
  width: 32
  n_hidden: 2
  activation: leaky_relu
  noise: scalar
  clip: false
  projection: false
  projection_width: 100
  substeps: 1
critic:
  hidden: [100, 100, 100, 100, 100]
  activation: leaky_relu
  layer_norm: false
  tanh_output: true
  include_actions: true
wgan:
  iterations: 8000
  later_iterations: 500
  batch: 256
  generator_lr: 8e-04
  critic_lr: 8e-05
  beta1: 0.0
  beta2: 0.9
  gp_weight: 10.0
  n_critic: 1
  generator_ema: 0.0
lode:
  latent_dim: 128
  encoder_hidden: 128
  head_hidden: 25
  field_width: 128
  field_hidden: 2
  field_activation: tanh
  kl_weight: 0.99
  solver: rk4_38
  substeps: 1
lsde:
  width: 100
  n_hidden: 2
  activation: tanh
  noise: scalar
  clip: true
ens:
  members: 7
  elites: 5
  hidden: [200, 200, 200, 200]
  activation: silu
  max_logvar: 0.5
  min_logvar: -10.0
  learnable_bounds: false
  truncated_init: false
  weight_decay: [2.5e-05, 5e-05, 7.5e-05, 7.5e-05, 1e-04]
  inference_chunk: 8192
ens_fit:
  lr: 0.001
  batch: 256
  holdout_ratio: 0.2
  improvement_threshold: 0.01
  max_stall: 5
  max_epochs: 0
  restore_best: false
policies: [oracle, ode, sde, ens]
models_from: ""
ensemble_sampling: gaussian
sac:
  hidden: 200
  lr: 0.001
  batch: 32
  gamma: 0.99
  tau: 0.005
  alpha: 0.3
  auto_alpha: false
  buffer_capacity: 300000
  log_std_min: -20.0
  log_std_max: 2.0
loop:
  n_episodes: 500
  max_episode_steps: 500
  random_episodes: 1
  monitor_every: 10
  monitor_episodes: 25
  final_eval_episodes: 1000
  max_env_steps: 0
  seed: 3
