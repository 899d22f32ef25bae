# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 12589
host: vm
started_utc: 2026-12-18T01:40:46Z
updated_utc: 2026-12-18T02:49:12Z
updated_unix: 1797562152
run_unit: epoch
run_total: 20
run_done: 14.8352
run_rate_per_s: 0.0036135220773435965
run_eta_s: 1429.2980337335566
run_eta_estimate: false
phase: epoch 15/20 env steps
phase_done: 4176
phase_total: 5000
phase_unit: steps
phase_line: "epoch 15/20 env steps: 4176/5000 steps (84%), 26.0 steps/s, elapsed 2m 40s, ETA 32s; run: epoch 15/20, ETA 23m 49s"
phase_rate_per_s: 26.049505818152937
phase_eta_s: 31.632078003790188
env_steps: 74162
last_eval_return: 576.7097621343994
last_eval_env_steps: 70000
