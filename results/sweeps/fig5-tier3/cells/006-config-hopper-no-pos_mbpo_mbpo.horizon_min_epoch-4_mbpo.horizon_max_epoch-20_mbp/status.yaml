# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/mbpo.yaml
seed: 0
state: running
pid: 25463
host: vm
started_utc: 2026-12-18T19:05:32Z
updated_utc: 2026-12-18T20:45:12Z
updated_unix: 1797626712
run_unit: epoch
run_total: 20
run_done: 7.4500000000000002
run_rate_per_s: 0.0011556479663567358
run_eta_s: 10859.708462573415
run_eta_estimate: false
phase: ensemble fit
phase_done: 0
phase_total: 0
phase_unit: epochs
phase_line: "ensemble fit: 0 epochs (until it stops improving), rate ?, elapsed 0s; run: epoch 8/20, ETA 3h 01m"
phase_rate_per_s: 0
env_steps: 36823
last_eval_return: 1311.7145637088686
last_eval_env_steps: 35000
