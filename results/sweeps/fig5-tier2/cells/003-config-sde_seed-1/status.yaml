# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/sde.yaml
seed: 1
state: running
pid: 19792
host: vm
started_utc: 2026-12-18T18:30:46Z
updated_utc: 2026-12-18T18:32:51Z
updated_unix: 1797618771
run_unit: epoch
run_total: 20
run_done: 0.90080000000000005
run_rate_per_s: 0.0072540231047000846
run_eta_s: 2632.9113823231542
run_eta_estimate: true
phase: epoch 1/20 env steps
phase_done: 4504
phase_total: 5000
phase_unit: steps
phase_line: "epoch 1/20 env steps: 4504/5000 steps (90%), 50.0 steps/s, elapsed 1m 30s, ETA 10s; run: epoch 1/20, ETA 43m 53s (estimate until one epoch has finished)"
phase_rate_per_s: 50.037127889951968
phase_eta_s: 9.9126392923843767
env_steps: 4000
