# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 12589
host: vm
started_utc: 2026-12-18T01:40:46Z
updated_utc: 2026-12-18T02:57:57Z
updated_unix: 1797562677
run_unit: epoch
run_total: 20
run_done: 17.599399999999999
run_rate_per_s: 0.0038004297662596865
run_eta_s: 631.66540303220165
run_eta_estimate: false
phase: epoch 18/20 env steps
phase_done: 2997
phase_total: 5000
phase_unit: steps
phase_line: "epoch 18/20 env steps: 2997/5000 steps (60%), 27.2 steps/s, elapsed 1m 50s, ETA 1m 14s; run: epoch 18/20, ETA 10m 32s"
phase_rate_per_s: 27.188979804597761
phase_eta_s: 73.669553414478798
env_steps: 87967
last_eval_return: 724.20856741687089
last_eval_env_steps: 85000
