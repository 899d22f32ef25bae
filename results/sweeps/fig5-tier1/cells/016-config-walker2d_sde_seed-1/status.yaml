# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 1
state: running
pid: 12838
host: vm
started_utc: 2026-12-18T01:54:02Z
updated_utc: 2026-12-18T02:13:54Z
updated_unix: 1797560034
run_unit: epoch
run_total: 20
run_done: 1.9306000000000001
run_rate_per_s: 0.0016208446714694109
run_eta_s: 11148.137954279608
run_eta_estimate: false
phase: epoch 2/20 env steps
phase_done: 4653
phase_total: 5000
phase_unit: steps
phase_line: "epoch 2/20 env steps: 4653/5000 steps (93%), 5.75 steps/s, elapsed 13m 30s, ETA 1m 00s; run: epoch 2/20, ETA 3h 05m"
phase_rate_per_s: 5.7479096573542821
phase_eta_s: 60.36977278444585
env_steps: 9553
last_eval_return: 226.27473960762416
last_eval_env_steps: 5000
