# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/walker2d/lsde.yaml
seed: 0
state: running
pid: 4158
host: vm
started_utc: 2026-12-18T11:14:50Z
updated_utc: 2026-12-18T11:17:31Z
updated_unix: 1797592651
run_unit: epoch
run_total: 20
run_done: 0.065799999999999997
run_rate_per_s: 0.00041000112029260515
run_eta_s: 48619.867150054561
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 329
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 329/5000 steps (7%), 11.0 steps/s, elapsed 30s, ETA 7m 06s; run: epoch 1/20, ETA 13h 30m (estimate until one epoch has finished)"
phase_rate_per_s: 10.954601934136129
phase_eta_s: 426.39614183008206
env_steps: 243
