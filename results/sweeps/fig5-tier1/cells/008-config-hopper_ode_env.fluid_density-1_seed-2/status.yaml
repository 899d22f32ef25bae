# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 2
state: running
pid: 30880
host: vm
started_utc: 2026-12-18T00:18:13Z
updated_utc: 2026-12-18T01:16:52Z
updated_unix: 1797556612
run_unit: epoch
run_total: 20
run_done: 12.8812
run_rate_per_s: 0.0033758170509143445
run_eta_s: 2108.7635652743279
run_eta_estimate: false
phase: epoch 13/20 env steps
phase_done: 4406
phase_total: 5000
phase_unit: steps
phase_line: "epoch 13/20 env steps: 4406/5000 steps (88%), 29.5 steps/s, elapsed 2m 29s, ETA 20s; run: epoch 13/20, ETA 35m 09s"
phase_rate_per_s: 29.508762477124314
phase_eta_s: 20.129614058213342
env_steps: 64295
last_eval_return: 804.37785910469427
last_eval_env_steps: 60000
