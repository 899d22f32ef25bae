# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 0
state: running
pid: 29235
host: vm
started_utc: 2026-12-17T21:53:15Z
updated_utc: 2026-12-17T22:26:27Z
updated_unix: 1797546387
run_unit: epoch
run_total: 20
run_done: 5.0490000000000004
run_rate_per_s: 0.0025358880634741088
run_eta_s: 5895.7649650818857
run_eta_estimate: false
phase: epoch 6/20 env steps
phase_done: 245
phase_total: 5000
phase_unit: steps
phase_line: "epoch 6/20 env steps: 245/5000 steps (5%), 26.3 steps/s, elapsed 9s, ETA 3m 01s; run: epoch 6/20, ETA 1h 38m"
phase_rate_per_s: 26.270859737228161
phase_eta_s: 180.9990250628052
env_steps: 25201
last_eval_return: 319.70101565976768
last_eval_env_steps: 25000
