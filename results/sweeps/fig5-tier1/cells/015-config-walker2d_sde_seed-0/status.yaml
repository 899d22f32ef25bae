# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 12589
host: vm
started_utc: 2026-12-18T01:40:46Z
updated_utc: 2026-12-18T02:18:50Z
updated_unix: 1797560330
run_unit: epoch
run_total: 20
run_done: 6.2464000000000004
run_rate_per_s: 0.0027354795292775019
run_eta_s: 5027.8570366902422
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 1232
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 1232/5000 steps (25%), 13.7 steps/s, elapsed 1m 30s, ETA 4m 35s; run: epoch 7/20, ETA 1h 23m"
phase_rate_per_s: 13.705141438467521
phase_eta_s: 274.93331731871052
env_steps: 31104
last_eval_return: 326.54524317979536
last_eval_env_steps: 30000
