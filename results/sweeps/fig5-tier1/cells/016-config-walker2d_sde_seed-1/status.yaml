# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 1
state: running
pid: 12838
host: vm
started_utc: 2026-12-18T01:54:02Z
updated_utc: 2026-12-18T02:49:12Z
updated_unix: 1797562152
run_unit: epoch
run_total: 20
run_done: 11.4352
run_rate_per_s: 0.0034557855966148945
run_eta_s: 2478.3944954193994
run_eta_estimate: false
phase: epoch 12/20 env steps
phase_done: 2176
phase_total: 5000
phase_unit: steps
phase_line: "epoch 12/20 env steps: 2176/5000 steps (44%), 27.2 steps/s, elapsed 1m 20s, ETA 1m 44s; run: epoch 12/20, ETA 41m 18s"
phase_rate_per_s: 27.1858477762311
phase_eta_s: 103.87757715869563
env_steps: 57065
last_eval_return: 762.33313762564444
last_eval_env_steps: 55000
