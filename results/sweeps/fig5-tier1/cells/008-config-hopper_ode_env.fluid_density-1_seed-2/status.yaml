# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 2
state: running
pid: 20685
host: vm
started_utc: 2026-12-17T23:43:59Z
updated_utc: 2026-12-17T23:47:48Z
updated_unix: 1797551268
run_unit: epoch
run_total: 20
run_done: 1.5528
run_rate_per_s: 0.006799296742698766
run_eta_s: 2713.104119158942
run_eta_estimate: false
phase: epoch 2/20 env steps
phase_done: 2764
phase_total: 5000
phase_unit: steps
phase_line: "epoch 2/20 env steps: 2764/5000 steps (55%), 34.5 steps/s, elapsed 1m 20s, ETA 1m 05s; run: epoch 2/20, ETA 45m 13s"
phase_rate_per_s: 34.47449554697225
phase_eta_s: 64.859542236184467
env_steps: 7717
last_eval_return: 245.11828298978034
last_eval_env_steps: 5000
