# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 0
state: running
pid: 12319
host: vm
started_utc: 2026-12-18T07:35:36Z
updated_utc: 2026-12-18T08:05:46Z
updated_unix: 1797581146
run_unit: epoch
run_total: 20
run_done: 2.5087999999999999
run_rate_per_s: 0.0013864949937537952
run_eta_s: 12615.407973918709
run_eta_estimate: false
phase: epoch 3/20 env steps
phase_done: 2544
phase_total: 5000
phase_unit: steps
phase_line: "epoch 3/20 env steps: 2544/5000 steps (51%), 11.5 steps/s, elapsed 3m 41s, ETA 3m 33s; run: epoch 3/20, ETA 3h 30m"
phase_rate_per_s: 11.512741363637859
phase_eta_s: 213.32886081824907
env_steps: 12432
last_eval_return: 393.45118381034678
last_eval_env_steps: 10000
