# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/sde.yaml
seed: 0
state: running
pid: 7110
host: vm
started_utc: 2026-12-21T20:38:02Z
updated_utc: 2026-12-21T22:56:03Z
updated_unix: 1797893763
run_unit: epoch
run_total: 20
run_done: 6.9614000000000003
run_rate_per_s: 0.00080632383889287461
run_eta_s: 16170.426038628211
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 4807
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 4807/5000 steps (96%), 5.60 steps/s, elapsed 14m 18s, ETA 34s; run: epoch 7/20, ETA 4h 29m"
phase_rate_per_s: 5.6042966363485984
phase_eta_s: 34.437863040338009
env_steps: 34795
last_eval_return: 375.27885353840594
last_eval_env_steps: 30000
