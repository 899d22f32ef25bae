# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sac.yaml
seed: 0
state: running
pid: 32206
host: vm
started_utc: 2026-12-18T00:39:26Z
updated_utc: 2026-12-18T00:44:24Z
updated_unix: 1797554664
run_unit: epoch
run_total: 20
run_done: 7.9042000000000003
run_rate_per_s: 0.026564061963170588
run_eta_s: 455.34451834851427
run_eta_estimate: false
phase: epoch 8/20 env steps
phase_done: 4521
phase_total: 5000
phase_unit: steps
phase_line: "epoch 8/20 env steps: 4521/5000 steps (90%), 151 steps/s, elapsed 30s, ETA 3s; run: epoch 8/20, ETA 7m 35s"
phase_rate_per_s: 150.67878102225785
phase_eta_s: 3.1789479364665385
env_steps: 39516
last_eval_return: 363.19726623773596
last_eval_env_steps: 35000
