# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/walker2d/lsde.yaml
seed: 0
state: running
pid: 4158
host: vm
started_utc: 2026-12-18T11:14:50Z
updated_utc: 2026-12-18T12:01:11Z
updated_unix: 1797595271
run_unit: epoch
run_total: 20
run_done: 4.4707999999999997
run_rate_per_s: 0.0016076733442574708
run_eta_s: 9659.4249419320968
run_eta_estimate: false
phase: epoch 5/20 env steps
phase_done: 2354
phase_total: 5000
phase_unit: steps
phase_line: "epoch 5/20 env steps: 2354/5000 steps (47%), 10.7 steps/s, elapsed 3m 41s, ETA 4m 08s; run: epoch 5/20, ETA 2h 40m"
phase_rate_per_s: 10.651279527021735
phase_eta_s: 248.42085810322013
env_steps: 22266
last_eval_return: 109.68298462705945
last_eval_env_steps: 20000
