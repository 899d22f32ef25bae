# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/mbpo.yaml
seed: 0
state: running
pid: 25463
host: vm
started_utc: 2026-12-18T19:05:32Z
updated_utc: 2026-12-18T19:09:42Z
updated_unix: 1797620982
run_unit: epoch
run_total: 20
run_done: 0.5
run_rate_per_s: 0.0020012341873715468
run_eta_s: 9743.9870471189643
run_eta_estimate: true
phase: ensemble fit
phase_done: 0
phase_total: 0
phase_unit: epochs
phase_line: "ensemble fit: 0 epochs (until it stops improving), rate ?, elapsed 0s; run: epoch 1/20, ETA 2h 42m (estimate until one epoch has finished)"
phase_rate_per_s: 0
env_steps: 2424
