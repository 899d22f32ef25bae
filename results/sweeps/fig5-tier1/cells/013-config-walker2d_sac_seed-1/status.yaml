# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sac.yaml
seed: 1
state: running
pid: 6216
host: vm
started_utc: 2026-12-18T01:01:37Z
updated_utc: 2026-12-18T01:10:01Z
updated_unix: 1797556201
run_unit: epoch
run_total: 20
run_done: 12.819599999999999
run_rate_per_s: 0.025487690737407646
run_eta_s: 281.72030467481727
run_eta_estimate: false
phase: epoch 13/20 env steps
phase_done: 4098
phase_total: 5000
phase_unit: steps
phase_line: "epoch 13/20 env steps: 4098/5000 steps (82%), 137 steps/s, elapsed 30s, ETA 7s; run: epoch 13/20, ETA 4m 42s"
phase_rate_per_s: 136.59992476080342
phase_eta_s: 6.6032247205074874
env_steps: 63961
last_eval_return: 632.45865782462499
last_eval_env_steps: 60000
