# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/sde.yaml
seed: 1
state: running
pid: 14509
host: vm
started_utc: 2026-12-22T09:35:00Z
updated_utc: 2026-12-22T09:36:47Z
updated_unix: 1797932207
run_unit: epoch
run_total: 20
run_done: 0.55859999999999999
run_rate_per_s: 0.0065126534571021966
run_eta_s: 2964.8268285560525
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 2793
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 2793/5000 steps (56%), 46.5 steps/s, elapsed 1m 00s, ETA 47s; run: epoch 1/20, ETA 49m 25s (estimate until one epoch has finished)"
phase_rate_per_s: 46.532510026322036
phase_eta_s: 47.429205919722939
env_steps: 2740
