# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 12589
host: vm
started_utc: 2026-12-18T01:40:46Z
updated_utc: 2026-12-18T01:43:15Z
updated_unix: 1797558195
run_unit: epoch
run_total: 20
run_done: 0.36099999999999999
run_rate_per_s: 0.0024271358162838937
run_eta_s: 8091.4301821266081
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 1805
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 1805/5000 steps (36%), 22.5 steps/s, elapsed 1m 20s, ETA 2m 22s; run: epoch 1/20, ETA 2h 14m (estimate until one epoch has finished)"
phase_rate_per_s: 22.521371603773193
phase_eta_s: 141.86524942666969
env_steps: 1709
