# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 0
state: running
pid: 29235
host: vm
started_utc: 2026-12-17T21:53:15Z
updated_utc: 2026-12-17T21:53:56Z
updated_unix: 1797544436
run_unit: epoch
run_total: 20
run_done: 0.30099999999999999
run_rate_per_s: 0.0075134552259178145
run_eta_s: 2621.8296918903443
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 1505
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 1505/5000 steps (30%), 37.8 steps/s, elapsed 40s, ETA 1m 33s; run: epoch 1/20, ETA 43m 42s (estimate until one epoch has finished)"
phase_rate_per_s: 37.771207244127282
phase_eta_s: 92.530799384057474
env_steps: 1477
