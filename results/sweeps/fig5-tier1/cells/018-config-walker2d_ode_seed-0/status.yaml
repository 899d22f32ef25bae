# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/ode.yaml
seed: 0
state: running
pid: 5874
host: vm
started_utc: 2026-12-18T04:09:47Z
updated_utc: 2026-12-18T04:25:33Z
updated_unix: 1797567933
run_unit: epoch
run_total: 20
run_done: 4.1021999999999998
run_rate_per_s: 0.0043412921638292679
run_eta_s: 3661.9972579724354
run_eta_estimate: false
phase: epoch 5/20 env steps
phase_done: 511
phase_total: 5000
phase_unit: steps
phase_line: "epoch 5/20 env steps: 511/5000 steps (10%), 10.2 steps/s, elapsed 50s, ETA 7m 21s; run: epoch 5/20, ETA 1h 01m"
phase_rate_per_s: 10.181167561849657
phase_eta_s: 440.91210293217728
env_steps: 20447
last_eval_return: 292.13934939540115
last_eval_env_steps: 20000
