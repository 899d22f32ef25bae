# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 1
state: running
pid: 12334
host: vm
started_utc: 2026-12-18T07:36:18Z
updated_utc: 2026-12-18T08:51:16Z
updated_unix: 1797583876
run_unit: epoch
run_total: 20
run_done: 6.8608000000000002
run_rate_per_s: 0.0015257184535349797
run_eta_s: 8611.8116809542553
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 4304
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 4304/5000 steps (86%), 10.2 steps/s, elapsed 7m 02s, ETA 1m 08s; run: epoch 7/20, ETA 2h 23m"
phase_rate_per_s: 10.200675057903471
phase_eta_s: 68.230778458209983
env_steps: 34100
last_eval_return: 675.62944528767514
last_eval_env_steps: 30000
