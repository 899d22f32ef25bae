# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/ode.yaml
seed: 1
state: running
pid: 21325
host: vm
started_utc: 2026-12-18T05:37:59Z
updated_utc: 2026-12-18T05:45:29Z
updated_unix: 1797572729
run_unit: epoch
run_total: 20
run_done: 2.6715999999999998
run_rate_per_s: 0.0059426330872889817
run_eta_s: 2915.9464744785691
run_eta_estimate: false
phase: epoch 3/20 env steps
phase_done: 3358
phase_total: 5000
phase_unit: steps
phase_line: "epoch 3/20 env steps: 3358/5000 steps (67%), 30.5 steps/s, elapsed 1m 50s, ETA 54s; run: epoch 3/20, ETA 48m 36s"
phase_rate_per_s: 30.461575566296684
phase_eta_s: 53.903974744390524
env_steps: 13187
last_eval_return: 370.33862254771748
last_eval_env_steps: 10000
