# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/walker2d/lsde.yaml
seed: 1
state: running
pid: 25230
host: vm
started_utc: 2026-12-18T14:35:01Z
updated_utc: 2026-12-18T14:41:43Z
updated_unix: 1797604903
run_unit: epoch
run_total: 20
run_done: 0.53300000000000003
run_rate_per_s: 0.0013246660963728502
run_eta_s: 14695.778848197135
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 2665
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 2665/5000 steps (53%), 9.83 steps/s, elapsed 4m 31s, ETA 3m 57s; run: epoch 1/20, ETA 4h 04m (estimate until one epoch has finished)"
phase_rate_per_s: 9.8331013003899077
phase_eta_s: 237.46323043650645
env_steps: 2530
