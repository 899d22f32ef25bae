experiment: mujoco-planning
method: mbpo
env: hopper-gauss-wind-no-pos
env_options:
  fluid_density: 1
seed: 1
threads: auto
epochs: 20
epoch_length: 5000
max_episode_steps: 1000
data:
  window: 10
  warmup_train_steps: 1500
  warmup_val_steps: 1000
val_ratio: 0.1
model_buffer_capacity: 100000
eval_episodes: 25
planning:
  population: 1700
  horizon: 10
  gamma: 0.99
  reward: faithful
  terminal_action: code
  precision: f32
  compare_f32: false
sac:
  hidden: 256
  lr: 3e-04
  batch: 128
  gamma: 0.99
  tau: 0.005
  alpha: 0.2
  auto_alpha: false
  buffer_capacity: 1000000
  log_std_min: -20.0
  log_std_max: 2.0
max_updates: 0
ode:
  width: 100
  n_hidden: 3
  activation: leaky_relu
  solver: euler
  substeps: 1
ode_optim:
  lr: 0.001
  weight_decay: 0.001
ode_fit:
  max_updates: 0
  batch: 128
  max_epochs: 500
  val_every: 1
  early_stopping: true
  restore_best: false
sde:
  width: 100
  n_hidden: 2
  activation: tanh
  noise: scalar
  clip: true
  projection: false
  projection_width: 100
  substeps: 1
critic:
  hidden: [100, 64, 64]
  activation: tanh
  layer_norm: true
  tanh_output: false
  include_actions: false
wgan:
  iterations: 5000
  later_iterations: 500
  batch: 128
  generator_lr: 8e-04
  critic_lr: 4e-05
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
mbpo:
  exploration_steps: 5000
  retrain_every: 250
  rollout_batch: 100000
  horizon_min_epoch: 4
  horizon_max_epoch: 20
  max_horizon: 15
  real_ratio: 0.05
  updates_per_step: 20
  min_pool: 1000
  update_throttle: 5.0
  env_pool_capacity: 1000000
  retain_epochs: 1
  truncation_is_terminal: true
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
  batch: 128
  holdout_ratio: 0.2
  improvement_threshold: 0.01
  max_stall: 5
  max_epochs: 0
  restore_best: false
  manual_gradients: true
