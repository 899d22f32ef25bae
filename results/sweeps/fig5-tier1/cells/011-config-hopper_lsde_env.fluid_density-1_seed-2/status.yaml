# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/hopper/lsde.yaml
seed: 2
state: running
pid: 4154
host: vm
started_utc: 2026-12-18T11:13:33Z
updated_utc: 2026-12-18T12:01:19Z
updated_unix: 1797595279
run_unit: epoch
run_total: 20
run_done: 4.7145999999999999
run_rate_per_s: 0.0016450367367151976
run_eta_s: 9291.8289657906498
run_eta_estimate: false
phase: epoch 5/20 env steps
phase_done: 3573
phase_total: 5000
phase_unit: steps
phase_line: "epoch 5/20 env steps: 3573/5000 steps (71%), 10.8 steps/s, elapsed 5m 32s, ETA 2m 12s; run: epoch 5/20, ETA 2h 34m"
phase_rate_per_s: 10.774009659613254
phase_eta_s: 132.44836834972949
env_steps: 23400
last_eval_return: 623.09909435488862
last_eval_env_steps: 20000
