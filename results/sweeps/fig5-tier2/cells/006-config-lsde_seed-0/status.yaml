# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 12345
host: vm
started_utc: 2026-12-21T22:48:28Z
updated_utc: 2026-12-21T22:48:39Z
updated_unix: 1797893319
run_unit: epoch
run_total: 20
run_done: 0
run_rate_per_s: 0
run_eta_estimate: true
phase: lode fit
phase_done: 71
phase_total: 500
phase_unit: epochs
phase_line: "lode fit: 71/500 epochs (14%), 7.08 epochs/s, elapsed 10s, ETA 1m 01s; run: epoch 1/20, ETA ? (estimate until one epoch has finished)"
phase_rate_per_s: 7.0834725712073769
phase_eta_s: 60.563515378570457
