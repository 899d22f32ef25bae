# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 2
state: running
pid: 30880
host: vm
started_utc: 2026-12-18T00:18:13Z
updated_utc: 2026-12-18T00:44:16Z
updated_unix: 1797554656
run_unit: epoch
run_total: 20
run_done: 6.1013999999999999
run_rate_per_s: 0.0032631003165515485
run_eta_s: 4259.3235425529519
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 507
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 507/5000 steps (10%), 25.3 steps/s, elapsed 20s, ETA 2m 58s; run: epoch 7/20, ETA 1h 10m"
phase_rate_per_s: 25.282912919448222
phase_eta_s: 177.7089536444939
env_steps: 30410
last_eval_return: 400.53466454338502
last_eval_env_steps: 30000
