# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/sde.yaml
seed: 0
state: running
pid: 7110
host: vm
started_utc: 2026-12-21T20:38:02Z
updated_utc: 2026-12-21T22:48:49Z
updated_unix: 1797893329
run_unit: epoch
run_total: 20
run_done: 6.5327999999999999
run_rate_per_s: 0.0007950282181826161
run_eta_s: 16939.272961637969
run_eta_estimate: false
phase: epoch 7/20 env steps
phase_done: 2664
phase_total: 5000
phase_unit: steps
phase_line: "epoch 7/20 env steps: 2664/5000 steps (53%), 6.29 steps/s, elapsed 7m 04s, ETA 6m 12s; run: epoch 7/20, ETA 4h 42m"
phase_rate_per_s: 6.2878045697700244
phase_eta_s: 371.51281883518192
env_steps: 32594
last_eval_return: 375.27885353840594
last_eval_env_steps: 30000
