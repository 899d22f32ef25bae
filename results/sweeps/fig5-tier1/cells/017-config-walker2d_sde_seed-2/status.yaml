# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 2
state: running
pid: 703
host: vm
started_utc: 2026-12-18T03:42:39Z
updated_utc: 2026-12-18T03:45:44Z
updated_unix: 1797565544
run_unit: epoch
run_total: 20
run_done: 0.48139999999999999
run_rate_per_s: 0.0026084799369894664
run_eta_s: 7482.748754635646
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 2407
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 2407/5000 steps (48%), 21.8 steps/s, elapsed 1m 50s, ETA 1m 59s; run: epoch 1/20, ETA 2h 04m (estimate until one epoch has finished)"
phase_rate_per_s: 21.835785524352879
phase_eta_s: 118.75002147772953
env_steps: 2258
