# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 1
state: running
pid: 12334
host: vm
started_utc: 2026-12-18T07:36:18Z
updated_utc: 2026-12-18T08:05:46Z
updated_unix: 1797581146
run_unit: epoch
run_total: 20
run_done: 2.3633999999999999
run_rate_per_s: 0.0013374363278013169
run_eta_s: 13186.870756676508
run_eta_estimate: false
phase: epoch 3/20 env steps
phase_done: 1817
phase_total: 5000
phase_unit: steps
phase_line: "epoch 3/20 env steps: 1817/5000 steps (36%), 12.1 steps/s, elapsed 2m 31s, ETA 4m 24s; run: epoch 3/20, ETA 3h 39m"
phase_rate_per_s: 12.069214802357472
phase_eta_s: 263.72883838128945
env_steps: 11801
last_eval_return: 319.90424975435423
last_eval_env_steps: 10000
