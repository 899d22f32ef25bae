# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sac.yaml
seed: 1
state: running
pid: 6216
host: vm
started_utc: 2026-12-18T01:01:37Z
updated_utc: 2026-12-18T01:02:44Z
updated_unix: 1797555764
run_unit: epoch
run_total: 20
run_done: 2.2456
run_rate_per_s: 0.033550961695682724
run_eta_s: 529.17708174918289
run_eta_estimate: false
phase: epoch 3/20 env steps
phase_done: 1228
phase_total: 5000
phase_unit: steps
phase_line: "epoch 3/20 env steps: 1228/5000 steps (25%), 123 steps/s, elapsed 10s, ETA 31s; run: epoch 3/20, ETA 8m 49s"
phase_rate_per_s: 122.80439015867297
phase_eta_s: 30.715514283538869
env_steps: 11225
last_eval_return: 284.75480000177521
last_eval_env_steps: 10000
