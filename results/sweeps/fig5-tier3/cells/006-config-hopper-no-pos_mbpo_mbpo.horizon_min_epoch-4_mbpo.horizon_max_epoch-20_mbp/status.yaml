# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/mbpo.yaml
seed: 0
state: running
pid: 25463
host: vm
started_utc: 2026-12-18T19:05:32Z
updated_utc: 2026-12-18T21:05:43Z
updated_unix: 1797627943
run_unit: epoch
run_total: 20
run_done: 8.6500000000000004
run_rate_per_s: 0.0011229247816101628
run_eta_s: 10107.533635267382
run_eta_estimate: false
phase: ensemble fit
phase_done: 12
phase_total: 0
phase_unit: epochs
phase_line: "ensemble fit: 12 epochs (until it stops improving), 0.508 epochs/s, elapsed 24s; run: epoch 9/20, ETA 2h 48m"
phase_rate_per_s: 0.50794834673432154
env_steps: 43121
last_eval_return: 41.670742880914474
last_eval_env_steps: 40000
