# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 0
state: running
pid: 12319
host: vm
started_utc: 2026-12-18T07:35:36Z
updated_utc: 2026-12-18T08:51:18Z
updated_unix: 1797583878
run_unit: epoch
run_total: 20
run_done: 6.9795999999999996
run_rate_per_s: 0.0015366766022839322
run_eta_s: 8473.0905518103391
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 4898
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 4898/5000 steps (98%), 10.8 steps/s, elapsed 7m 32s, ETA 9s; run: epoch 7/20, ETA 2h 21m"
phase_rate_per_s: 10.837416881187286
phase_eta_s: 9.4118368904920686
env_steps: 34639
last_eval_return: 481.59086829096691
last_eval_env_steps: 30000
