# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 0
state: running
pid: 12319
host: vm
started_utc: 2026-12-18T07:35:36Z
updated_utc: 2026-12-18T07:38:40Z
updated_unix: 1797579520
run_unit: epoch
run_total: 20
run_done: 0.10879999999999999
run_rate_per_s: 0.00059059842439004558
run_eta_s: 33679.737666999543
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 544
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 544/5000 steps (11%), 10.8 steps/s, elapsed 50s, ETA 6m 51s; run: epoch 1/20, ETA 9h 21m (estimate until one epoch has finished)"
phase_rate_per_s: 10.833452458627015
phase_eta_s: 411.31855398982702
env_steps: 521
