# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 25574
host: vm
started_utc: 2026-12-21T23:36:51Z
updated_utc: 2026-12-22T01:43:27Z
updated_unix: 1797903807
run_unit: epoch
run_total: 20
run_done: 7.6692
run_rate_per_s: 0.0011880492633689595
run_eta_s: 10379.030887181787
run_eta_estimate: false
phase: epoch 8/20 env steps
phase_done: 3346
phase_total: 5000
phase_unit: steps
phase_line: "epoch 8/20 env steps: 3346/5000 steps (67%), 6.26 steps/s, elapsed 8m 54s, ETA 4m 24s; run: epoch 8/20, ETA 2h 52m"
phase_rate_per_s: 6.2622121218204008
phase_eta_s: 264.12391784633263
env_steps: 38000
last_eval_return: 47.446521903670074
last_eval_env_steps: 35000
