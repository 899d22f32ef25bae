# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 0
state: running
pid: 29235
host: vm
started_utc: 2026-12-17T21:53:15Z
updated_utc: 2026-12-17T22:50:43Z
updated_unix: 1797547843
run_unit: epoch
run_total: 20
run_done: 7.8574000000000002
run_rate_per_s: 0.0022793837405738217
run_eta_s: 5327.1416233508671
run_eta_estimate: false
phase: epoch 8/20 env steps
phase_done: 4287
phase_total: 5000
phase_unit: steps
phase_line: "epoch 8/20 env steps: 4287/5000 steps (86%), 18.2 steps/s, elapsed 3m 56s, ETA 39s; run: epoch 8/20, ETA 1h 28m"
phase_rate_per_s: 18.152982906915845
phase_eta_s: 39.277291432272783
env_steps: 39203
last_eval_return: 286.59346406321657
last_eval_env_steps: 35000
