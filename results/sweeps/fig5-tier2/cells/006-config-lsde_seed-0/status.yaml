# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 28451
host: vm
started_utc: 2026-12-18T20:06:13Z
updated_utc: 2026-12-18T20:09:01Z
updated_unix: 1797624541
run_unit: epoch
run_total: 20
run_done: 0.25040000000000001
run_rate_per_s: 0.0014954518563526408
run_eta_s: 13206.443200497702
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 1252
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 1252/5000 steps (25%), 20.8 steps/s, elapsed 1m 00s, ETA 3m 00s; run: epoch 1/20, ETA 3h 40m (estimate until one epoch has finished)"
phase_rate_per_s: 20.820492708121513
phase_eta_s: 180.01495221762963
env_steps: 1000
