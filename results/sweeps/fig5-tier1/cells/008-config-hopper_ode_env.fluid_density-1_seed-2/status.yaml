# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 2
state: running
pid: 30880
host: vm
started_utc: 2026-12-18T00:18:13Z
updated_utc: 2026-12-18T01:10:01Z
updated_unix: 1797556201
run_unit: epoch
run_total: 20
run_done: 10.4712
run_rate_per_s: 0.0030474431986232185
run_eta_s: 3126.8179188064755
run_eta_estimate: false
phase: epoch 11/20 env steps
phase_done: 2356
phase_total: 5000
phase_unit: steps
phase_line: "epoch 11/20 env steps: 2356/5000 steps (47%), 21.4 steps/s, elapsed 1m 50s, ETA 2m 04s; run: epoch 11/20, ETA 52m 07s"
phase_rate_per_s: 21.38501529618776
phase_eta_s: 123.63797562825862
env_steps: 51993
last_eval_return: 445.7574193607968
last_eval_env_steps: 50000
