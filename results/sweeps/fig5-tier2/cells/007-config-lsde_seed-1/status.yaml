# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 1
state: running
pid: 25686
host: vm
started_utc: 2026-12-21T23:38:07Z
updated_utc: 2026-12-22T01:43:26Z
updated_unix: 1797903806
run_unit: epoch
run_total: 20
run_done: 7.8666
run_rate_per_s: 0.0012367744642595518
run_eta_s: 9810.5195010346379
run_eta_estimate: false
phase: epoch 8/20 env steps
phase_done: 4333
phase_total: 5000
phase_unit: steps
phase_line: "epoch 8/20 env steps: 4333/5000 steps (87%), 7.41 steps/s, elapsed 9m 44s, ETA 1m 30s; run: epoch 8/20, ETA 2h 43m"
phase_rate_per_s: 7.4131888297306601
phase_eta_s: 89.974775406366362
env_steps: 39000
last_eval_return: 49.822563158535132
last_eval_env_steps: 35000
