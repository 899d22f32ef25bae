# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 2
state: running
pid: 703
host: vm
started_utc: 2026-12-18T03:42:39Z
updated_utc: 2026-12-18T04:19:04Z
updated_unix: 1797567544
run_unit: epoch
run_total: 20
run_done: 4.8948
run_rate_per_s: 0.0022413884492740381
run_eta_s: 6739.2155986582393
run_eta_estimate: false
phase: epoch 5/20 env steps
phase_done: 4474
phase_total: 5000
phase_unit: steps
phase_line: "epoch 5/20 env steps: 4474/5000 steps (89%), 17.2 steps/s, elapsed 4m 21s, ETA 31s; run: epoch 5/20, ETA 1h 52m"
phase_rate_per_s: 17.157684897353231
phase_eta_s: 30.656816647864975
env_steps: 24336
last_eval_return: 445.51445245918529
last_eval_env_steps: 20000
