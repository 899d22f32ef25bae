# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 28451
host: vm
started_utc: 2026-12-18T20:06:13Z
updated_utc: 2026-12-18T21:05:39Z
updated_unix: 1797627939
run_unit: epoch
run_total: 20
run_done: 11.681799999999999
run_rate_per_s: 0.0033308126816590376
run_eta_s: 2497.3484836910147
run_eta_estimate: false
phase: epoch 12/20 env steps
phase_done: 3409
phase_total: 5000
phase_unit: steps
phase_line: "epoch 12/20 env steps: 3409/5000 steps (68%), 22.7 steps/s, elapsed 2m 30s, ETA 1m 10s; run: epoch 12/20, ETA 41m 37s"
phase_rate_per_s: 22.703107932932586
phase_eta_s: 70.078511043509309
env_steps: 58000
last_eval_return: 51.743419961155588
last_eval_env_steps: 55000
