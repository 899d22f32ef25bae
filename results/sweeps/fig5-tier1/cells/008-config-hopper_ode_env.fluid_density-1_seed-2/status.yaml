# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 2
state: running
pid: 30880
host: vm
started_utc: 2026-12-18T00:18:13Z
updated_utc: 2026-12-18T00:39:21Z
updated_unix: 1797554361
run_unit: epoch
run_total: 20
run_done: 4.8155999999999999
run_rate_per_s: 0.003008960629326977
run_eta_s: 5046.3937121690888
run_eta_estimate: false
phase: epoch 5/20 env steps
phase_done: 4078
phase_total: 5000
phase_unit: steps
phase_line: "epoch 5/20 env steps: 4078/5000 steps (82%), 29.1 steps/s, elapsed 2m 20s, ETA 32s; run: epoch 5/20, ETA 1h 24m"
phase_rate_per_s: 29.071046338330881
phase_eta_s: 31.715404711261481
env_steps: 23968
last_eval_return: 326.24093735825255
last_eval_env_steps: 20000
