# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 28451
host: vm
started_utc: 2026-12-18T20:06:13Z
updated_utc: 2026-12-18T20:45:11Z
updated_unix: 1797626711
run_unit: epoch
run_total: 20
run_done: 6.8129999999999997
run_rate_per_s: 0.0029373834445165594
run_eta_s: 4489.3696206456098
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 4065
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 4065/5000 steps (81%), 14.0 steps/s, elapsed 4m 51s, ETA 1m 07s; run: epoch 7/20, ETA 1h 14m"
phase_rate_per_s: 13.972643871525579
phase_eta_s: 66.916469681547369
env_steps: 34000
last_eval_return: 45.265289245660618
last_eval_env_steps: 30000
