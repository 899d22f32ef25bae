# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 0
state: running
pid: 12589
host: vm
started_utc: 2026-12-18T01:40:46Z
updated_utc: 2026-12-18T02:13:54Z
updated_unix: 1797560034
run_unit: epoch
run_total: 20
run_done: 5.3864000000000001
run_rate_per_s: 0.0027100843613971897
run_eta_s: 5392.3044640816743
run_eta_estimate: false
phase: epoch 6/20 env steps
phase_done: 1932
phase_total: 5000
phase_unit: steps
phase_line: "epoch 6/20 env steps: 1932/5000 steps (39%), 3.69 steps/s, elapsed 8m 43s, ETA 13m 51s; run: epoch 6/20, ETA 1h 29m"
phase_rate_per_s: 3.692424510612748
phase_eta_s: 830.89037871511516
env_steps: 26753
last_eval_return: 408.05039007832778
last_eval_env_steps: 25000
