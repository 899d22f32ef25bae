# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/walker2d/lsde.yaml
seed: 2
state: running
pid: 26314
host: vm
started_utc: 2026-12-18T14:44:43Z
updated_utc: 2026-12-18T14:50:31Z
updated_unix: 1797605431
run_unit: epoch
run_total: 20
run_done: 0.43759999999999999
run_rate_per_s: 0.0012592607292280979
run_eta_s: 15534.828924579715
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 2188
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 2188/5000 steps (44%), 10.4 steps/s, elapsed 3m 31s, ETA 4m 31s; run: epoch 1/20, ETA 4h 18m (estimate until one epoch has finished)"
phase_rate_per_s: 10.371669276684921
phase_eta_s: 271.12318422274211
env_steps: 2115
