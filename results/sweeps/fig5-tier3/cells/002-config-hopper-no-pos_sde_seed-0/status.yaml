# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/sde.yaml
seed: 0
state: running
pid: 7110
host: vm
started_utc: 2026-12-21T20:38:02Z
updated_utc: 2026-12-21T22:24:36Z
updated_unix: 1797891876
run_unit: epoch
run_total: 20
run_done: 4.4794
run_rate_per_s: 0.00063197940217423832
run_eta_s: 24558.711797573636
run_eta_estimate: false
phase: epoch 5/20 env steps
phase_done: 2397
phase_total: 5000
phase_unit: steps
phase_line: "epoch 5/20 env steps: 2397/5000 steps (48%), 0.881 steps/s, elapsed 45m 20s, ETA 49m 14s; run: epoch 5/20, ETA 6h 49m"
phase_rate_per_s: 0.88122069891704635
phase_eta_s: 2953.8570793887279
env_steps: 22320
last_eval_return: 276.88697411578397
last_eval_env_steps: 20000
