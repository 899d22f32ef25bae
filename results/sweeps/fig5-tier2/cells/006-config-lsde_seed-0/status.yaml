# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 25574
host: vm
started_utc: 2026-12-21T23:36:51Z
updated_utc: 2026-12-22T02:08:38Z
updated_unix: 1797905318
run_unit: epoch
run_total: 20
run_done: 9.4011999999999993
run_rate_per_s: 0.0011790809244371563
run_eta_s: 8989.0352564726818
run_eta_estimate: false
phase: epoch 10/20 env steps
phase_done: 2006
phase_total: 5000
phase_unit: steps
phase_line: "epoch 10/20 env steps: 2006/5000 steps (40%), 5.52 steps/s, elapsed 6m 03s, ETA 9m 02s; run: epoch 10/20, ETA 2h 29m"
phase_rate_per_s: 5.5224257306396778
phase_eta_s: 542.15305846280648
env_steps: 47000
last_eval_return: 45.914621696486904
last_eval_env_steps: 45000
