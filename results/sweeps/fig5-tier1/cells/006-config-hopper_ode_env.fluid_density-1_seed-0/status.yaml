# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 0
state: running
pid: 29235
host: vm
started_utc: 2026-12-17T21:53:15Z
updated_utc: 2026-12-17T21:54:06Z
updated_unix: 1797544446
run_unit: epoch
run_total: 20
run_done: 0.37680000000000002
run_rate_per_s: 0.0075263134529006256
run_eta_s: 2607.2791311179394
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 1884
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 1884/5000 steps (38%), 37.8 steps/s, elapsed 50s, ETA 1m 22s; run: epoch 1/20, ETA 43m 27s (estimate until one epoch has finished)"
phase_rate_per_s: 37.79486202199616
phase_eta_s: 82.445068808202691
env_steps: 1842
