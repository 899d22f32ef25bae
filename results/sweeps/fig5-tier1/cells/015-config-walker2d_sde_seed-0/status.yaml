# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 29346
host: vm
started_utc: 2026-12-18T03:24:32Z
updated_utc: 2026-12-18T03:38:37Z
updated_unix: 1797565117
run_unit: epoch
run_total: 20
run_done: 19.190200000000001
run_rate_per_s: 0.0025934860451928658
run_eta_s: 312.24382390682115
run_eta_estimate: false
phase: epoch 20/20 env steps
phase_done: 951
phase_total: 5000
phase_unit: steps
phase_line: "epoch 20/20 env steps: 951/5000 steps (19%), 11.9 steps/s, elapsed 1m 20s, ETA 5m 42s; run: epoch 20/20, ETA 5m 12s"
phase_rate_per_s: 11.851441555157292
phase_eta_s: 341.64620237594903
env_steps: 95839
last_eval_return: 676.12071929799731
last_eval_env_steps: 95000
