# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 2
state: running
pid: 4154
host: vm
started_utc: 2026-12-18T11:13:33Z
updated_utc: 2026-12-18T11:17:38Z
updated_unix: 1797592658
run_unit: epoch
run_total: 20
run_done: 0.20660000000000001
run_rate_per_s: 0.00084339254727236511
run_eta_s: 23468.786941518847
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 1033
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 1033/5000 steps (21%), 10.3 steps/s, elapsed 1m 40s, ETA 6m 24s; run: epoch 1/20, ETA 6h 31m (estimate until one epoch has finished)"
phase_rate_per_s: 10.321798057630096
phase_eta_s: 384.33226244602878
env_steps: 990
