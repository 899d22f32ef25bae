# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 1
state: running
pid: 12838
host: vm
started_utc: 2026-12-18T01:54:02Z
updated_utc: 2026-12-18T01:56:23Z
updated_unix: 1797558983
run_unit: epoch
run_total: 20
run_done: 0.33660000000000001
run_rate_per_s: 0.0024079865096224302
run_eta_s: 8165.9095353832363
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 1683
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 1683/5000 steps (34%), 24.0 steps/s, elapsed 1m 10s, ETA 2m 18s; run: epoch 1/20, ETA 2h 16m (estimate until one epoch has finished)"
phase_rate_per_s: 23.998979499394995
phase_eta_s: 138.21421032021883
env_steps: 1669
