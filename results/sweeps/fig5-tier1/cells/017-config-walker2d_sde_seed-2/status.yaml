# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 2
state: running
pid: 703
host: vm
started_utc: 2026-12-18T03:42:39Z
updated_utc: 2026-12-18T04:25:38Z
updated_unix: 1797567938
run_unit: epoch
run_total: 20
run_done: 6.1829999999999998
run_rate_per_s: 0.0023984151234778027
run_eta_s: 5760.8876231420563
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 915
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 915/5000 steps (18%), 11.4 steps/s, elapsed 1m 21s, ETA 6m 00s; run: epoch 7/20, ETA 1h 36m"
phase_rate_per_s: 11.362039129603984
phase_eta_s: 359.53053438765795
env_steps: 30865
last_eval_return: 468.04783830186409
last_eval_env_steps: 30000
