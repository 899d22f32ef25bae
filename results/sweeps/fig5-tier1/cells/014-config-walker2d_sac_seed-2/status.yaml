# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sac.yaml
seed: 2
state: running
pid: 8161
host: vm
started_utc: 2026-12-18T01:13:51Z
updated_utc: 2026-12-18T01:16:50Z
updated_unix: 1797556610
run_unit: epoch
run_total: 20
run_done: 6.7455999999999996
run_rate_per_s: 0.037803793277458905
run_eta_s: 350.61031845984462
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 3728
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 3728/5000 steps (75%), 186 steps/s, elapsed 20s, ETA 7s; run: epoch 7/20, ETA 5m 51s"
phase_rate_per_s: 186.35989861112455
phase_eta_s: 6.8255027475319165
env_steps: 33675
last_eval_return: 538.80501358335357
last_eval_env_steps: 30000
