# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-vel/sac.yaml
seed: 1
state: running
pid: 10345
host: vm
started_utc: 2026-12-21T22:22:13Z
updated_utc: 2026-12-21T22:24:30Z
updated_unix: 1797891870
run_unit: epoch
run_total: 20
run_done: 1.5868
run_rate_per_s: 0.011637518238271709
run_eta_s: 1582.2273807009344
run_eta_estimate: false
phase: epoch 2/20 env steps
phase_done: 2934
phase_total: 5000
phase_unit: steps
phase_line: "epoch 2/20 env steps: 2934/5000 steps (59%), 73.3 steps/s, elapsed 40s, ETA 28s; run: epoch 2/20, ETA 26m 22s"
phase_rate_per_s: 73.319861365079007
phase_eta_s: 28.177903797619567
env_steps: 7913
last_eval_return: 203.03145510413174
last_eval_env_steps: 5000
