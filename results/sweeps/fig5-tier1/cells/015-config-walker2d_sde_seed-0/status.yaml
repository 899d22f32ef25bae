# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 12589
host: vm
started_utc: 2026-12-18T01:40:46Z
updated_utc: 2026-12-18T01:56:20Z
updated_unix: 1797558980
run_unit: epoch
run_total: 20
run_done: 3.8273999999999999
run_rate_per_s: 0.0041017591010636028
run_eta_s: 3942.8449115420694
run_eta_estimate: false
phase: epoch 4/20 env steps
phase_done: 4137
phase_total: 5000
phase_unit: steps
phase_line: "epoch 4/20 env steps: 4137/5000 steps (83%), 24.3 steps/s, elapsed 2m 50s, ETA 36s; run: epoch 4/20, ETA 1h 05m"
phase_rate_per_s: 24.282649106270238
phase_eta_s: 35.539779709502831
env_steps: 19120
last_eval_return: 312.25277662575883
last_eval_env_steps: 15000
