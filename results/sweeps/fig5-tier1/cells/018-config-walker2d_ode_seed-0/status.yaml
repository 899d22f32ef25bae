# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/ode.yaml
seed: 0
state: running
pid: 5874
host: vm
started_utc: 2026-12-18T04:09:47Z
updated_utc: 2026-12-18T04:19:11Z
updated_unix: 1797567551
run_unit: epoch
run_total: 20
run_done: 2.5983999999999998
run_rate_per_s: 0.0046107927898989308
run_eta_s: 3774.1015033515414
run_eta_estimate: false
phase: epoch 3/20 env steps
phase_done: 2992
phase_total: 5000
phase_unit: steps
phase_line: "epoch 3/20 env steps: 2992/5000 steps (60%), 18.6 steps/s, elapsed 2m 40s, ETA 1m 48s; run: epoch 3/20, ETA 1h 02m"
phase_rate_per_s: 18.64785308535734
phase_eta_s: 107.67995601470719
env_steps: 12823
last_eval_return: 86.495838583861385
last_eval_env_steps: 10000
