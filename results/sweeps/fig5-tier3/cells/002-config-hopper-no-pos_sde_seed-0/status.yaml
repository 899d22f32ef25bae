# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/sde.yaml
seed: 0
state: running
pid: 7110
host: vm
started_utc: 2026-12-21T20:38:02Z
updated_utc: 2026-12-21T22:52:52Z
updated_unix: 1797893572
run_unit: epoch
run_total: 20
run_done: 6.79
run_rate_per_s: 0.00080400904467307997
run_eta_s: 16430.163426048708
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 3950
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 3950/5000 steps (79%), 5.93 steps/s, elapsed 11m 06s, ETA 2m 57s; run: epoch 7/20, ETA 4h 33m"
phase_rate_per_s: 5.9323661640966661
phase_eta_s: 176.9951434142275
env_steps: 33887
last_eval_return: 375.27885353840594
last_eval_env_steps: 30000
