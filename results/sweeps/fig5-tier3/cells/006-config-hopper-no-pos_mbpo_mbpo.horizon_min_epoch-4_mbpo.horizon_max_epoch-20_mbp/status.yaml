# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/mbpo.yaml
seed: 0
state: running
pid: 25463
host: vm
started_utc: 2026-12-18T19:05:32Z
updated_utc: 2026-12-18T20:09:30Z
updated_unix: 1797624570
run_unit: epoch
run_total: 20
run_done: 5.8499999999999996
run_rate_per_s: 0.0014099838441801722
run_eta_s: 10035.57598082086
run_eta_estimate: false
phase: epoch 6/20 env steps
phase_done: 4250
phase_total: 5000
phase_unit: steps
phase_line: "epoch 6/20 env steps: 4250/5000 steps (85%), 4.95 steps/s, elapsed 14m 19s, ETA 2m 32s; run: epoch 6/20, ETA 2h 47m"
phase_rate_per_s: 4.9485655876771411
phase_eta_s: 151.55907034305881
env_steps: 28765
last_eval_return: 712.56070397147153
last_eval_env_steps: 25000
