# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 12345
host: vm
started_utc: 2026-12-21T22:48:28Z
updated_utc: 2026-12-21T22:56:06Z
updated_unix: 1797893766
run_unit: epoch
run_total: 20
run_done: 0
run_rate_per_s: 0
run_eta_estimate: true
phase: gan (WGAN-GP)
phase_done: 3618
phase_total: 5000
phase_unit: iterations
phase_line: "gan (WGAN-GP): 3618/5000 iterations (72%), 8.35 iterations/s, elapsed 7m 13s, ETA 2m 45s; run: epoch 1/20, ETA ? (estimate until one epoch has finished)"
phase_rate_per_s: 8.3513786927779528
phase_eta_s: 165.48165887808636
