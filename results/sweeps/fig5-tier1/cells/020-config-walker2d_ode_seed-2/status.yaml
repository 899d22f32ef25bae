# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/ode.yaml
seed: 2
state: running
pid: 21331
host: vm
started_utc: 2026-12-18T05:40:57Z
updated_utc: 2026-12-18T05:45:32Z
updated_unix: 1797572732
run_unit: epoch
run_total: 20
run_done: 1.6124000000000001
run_rate_per_s: 0.0058795631977904689
run_eta_s: 3127.3751776169415
run_eta_estimate: false
phase: epoch 2/20 env steps
phase_done: 3062
phase_total: 5000
phase_unit: steps
phase_line: "epoch 2/20 env steps: 3062/5000 steps (61%), 30.6 steps/s, elapsed 1m 40s, ETA 1m 03s; run: epoch 2/20, ETA 52m 07s"
phase_rate_per_s: 30.569970573729591
phase_eta_s: 63.395546794062895
env_steps: 7742
last_eval_return: 1042.7013455524209
last_eval_env_steps: 5000
