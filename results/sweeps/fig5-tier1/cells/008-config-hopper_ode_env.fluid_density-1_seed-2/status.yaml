# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 2
state: running
pid: 30880
host: vm
started_utc: 2026-12-18T00:18:13Z
updated_utc: 2026-12-18T01:43:06Z
updated_unix: 1797558186
run_unit: epoch
run_total: 20
run_done: 16.1614
run_rate_per_s: 0.0029766726331598415
run_eta_s: 1289.5606850543024
run_eta_estimate: false
phase: epoch 17/20 env steps
phase_done: 807
phase_total: 5000
phase_unit: steps
phase_line: "epoch 17/20 env steps: 807/5000 steps (16%), 27.7 steps/s, elapsed 29s, ETA 2m 31s; run: epoch 17/20, ETA 21m 30s"
phase_rate_per_s: 27.743514169165277
phase_eta_s: 151.13442278556724
env_steps: 80768
last_eval_return: 1063.9642438443641
last_eval_env_steps: 80000
