# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/ode.yaml
seed: 0
state: running
pid: 25467
host: vm
started_utc: 2026-12-18T19:06:55Z
updated_utc: 2026-12-18T19:09:30Z
updated_unix: 1797620970
run_unit: epoch
run_total: 20
run_done: 1.7633999999999999
run_rate_per_s: 0.011330038576063042
run_eta_s: 1609.5796918581054
run_eta_estimate: false
phase: epoch 2/20 env steps
phase_done: 3817
phase_total: 5000
phase_unit: steps
phase_line: "epoch 2/20 env steps: 3817/5000 steps (76%), 54.6 steps/s, elapsed 1m 10s, ETA 22s; run: epoch 2/20, ETA 26m 50s"
phase_rate_per_s: 54.63427742188798
phase_eta_s: 21.653073049082881
env_steps: 8000
last_eval_return: 51.195752513491236
last_eval_env_steps: 5000
