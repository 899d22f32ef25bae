# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 12589
host: vm
started_utc: 2026-12-18T01:40:46Z
updated_utc: 2026-12-18T02:57:17Z
updated_unix: 1797562637
run_unit: epoch
run_total: 20
run_done: 17.382000000000001
run_rate_per_s: 0.0037862364272414181
run_eta_s: 691.45180189062444
run_eta_estimate: false
phase: epoch 18/20 env steps
phase_done: 1910
phase_total: 5000
phase_unit: steps
phase_line: "epoch 18/20 env steps: 1910/5000 steps (38%), 27.2 steps/s, elapsed 1m 10s, ETA 1m 54s; run: epoch 18/20, ETA 11m 31s"
phase_rate_per_s: 27.219739403709571
phase_eta_s: 113.52055778972253
env_steps: 86759
last_eval_return: 724.20856741687089
last_eval_env_steps: 85000
