# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/sde.yaml
seed: 0
state: running
pid: 19788
host: vm
started_utc: 2026-12-18T18:28:53Z
updated_utc: 2026-12-18T18:32:44Z
updated_unix: 1797618764
run_unit: epoch
run_total: 20
run_done: 1.7886
run_rate_per_s: 0.0077176060313320343
run_eta_s: 2359.7213858889827
run_eta_estimate: false
phase: epoch 2/20 env steps
phase_done: 3943
phase_total: 5000
phase_unit: steps
phase_line: "epoch 2/20 env steps: 3943/5000 steps (79%), 49.2 steps/s, elapsed 1m 20s, ETA 21s; run: epoch 2/20, ETA 39m 20s"
phase_rate_per_s: 49.224890696003989
phase_eta_s: 21.47287652760204
env_steps: 8000
last_eval_return: 35.086337062399842
last_eval_env_steps: 5000
