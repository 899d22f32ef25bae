# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 1
state: running
pid: 12838
host: vm
started_utc: 2026-12-18T01:54:02Z
updated_utc: 2026-12-18T02:18:53Z
updated_unix: 1797560333
run_unit: epoch
run_total: 20
run_done: 2.8007999999999997
run_rate_per_s: 0.0018796228829091315
run_eta_s: 9150.346144637504
run_eta_estimate: false
phase: epoch 3/20 env steps
phase_done: 4004
phase_total: 5000
phase_unit: steps
phase_line: "epoch 3/20 env steps: 4004/5000 steps (80%), 14.8 steps/s, elapsed 4m 31s, ETA 1m 07s; run: epoch 3/20, ETA 2h 32m"
phase_rate_per_s: 14.778961697018655
phase_eta_s: 67.393097053693708
env_steps: 13961
last_eval_return: 174.03420658212451
last_eval_env_steps: 10000
