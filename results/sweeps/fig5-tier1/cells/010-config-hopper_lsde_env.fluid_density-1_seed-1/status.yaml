# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 1
state: running
pid: 12334
host: vm
started_utc: 2026-12-18T07:36:18Z
updated_utc: 2026-12-18T07:38:39Z
updated_unix: 1797579519
run_unit: epoch
run_total: 20
run_done: 0
run_rate_per_s: 0
run_eta_estimate: true
phase: gan (WGAN-GP)
phase_done: 4964
phase_total: 5000
phase_unit: iterations
phase_line: "gan (WGAN-GP): 4964/5000 iterations (99%), 38.4 iterations/s, elapsed 2m 09s, ETA 1s; run: epoch 1/20, ETA ? (estimate until one epoch has finished)"
phase_rate_per_s: 38.426160982221248
phase_eta_s: 0.93686173897663716
