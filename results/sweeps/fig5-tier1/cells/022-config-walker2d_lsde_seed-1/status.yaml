# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/walker2d/lsde.yaml
seed: 1
state: running
pid: 25230
host: vm
started_utc: 2026-12-18T14:35:01Z
updated_utc: 2026-12-18T14:50:36Z
updated_unix: 1797605436
run_unit: epoch
run_total: 20
run_done: 1.6428
run_rate_per_s: 0.0017566269112582308
run_eta_s: 10450.255476759812
run_eta_estimate: false
phase: epoch 2/20 env steps
phase_done: 3214
phase_total: 5000
phase_unit: steps
phase_line: "epoch 2/20 env steps: 3214/5000 steps (64%), 11.0 steps/s, elapsed 4m 51s, ETA 2m 42s; run: epoch 2/20, ETA 2h 54m"
phase_rate_per_s: 11.029984339264313
phase_eta_s: 161.92226072726447
env_steps: 8141
last_eval_return: 199.22355825552287
last_eval_env_steps: 5000
