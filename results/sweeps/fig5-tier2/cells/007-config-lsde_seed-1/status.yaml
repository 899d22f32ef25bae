# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 1
state: running
pid: 25686
host: vm
started_utc: 2026-12-21T23:38:07Z
updated_utc: 2026-12-22T02:08:47Z
updated_unix: 1797905327
run_unit: epoch
run_total: 20
run_done: 9.7002000000000006
run_rate_per_s: 0.0012300117917494649
run_eta_s: 8373.7408609314498
run_eta_estimate: false
phase: epoch 10/20 env steps
phase_done: 3501
phase_total: 5000
phase_unit: steps
phase_line: "epoch 10/20 env steps: 3501/5000 steps (70%), 6.31 steps/s, elapsed 9m 15s, ETA 3m 58s; run: epoch 10/20, ETA 2h 19m"
phase_rate_per_s: 6.3069997682090078
phase_eta_s: 237.67243619634212
env_steps: 48000
last_eval_return: 50.127962001305903
last_eval_env_steps: 45000
