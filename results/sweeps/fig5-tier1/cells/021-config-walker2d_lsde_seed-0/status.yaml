# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier1/configs/walker2d/lsde.yaml
seed: 0
state: running
pid: 19464
host: vm
started_utc: 2026-12-18T12:24:33Z
updated_utc: 2026-12-18T14:41:45Z
updated_unix: 1797604905
run_unit: epoch
run_total: 20
run_done: 19.6538
run_rate_per_s: 0.0019016517416584684
run_eta_s: 182.05226141883986
run_eta_estimate: false
phase: epoch 20/20 env steps
phase_done: 3269
phase_total: 5000
phase_unit: steps
phase_line: "epoch 20/20 env steps: 3269/5000 steps (65%), 10.2 steps/s, elapsed 5m 22s, ETA 2m 50s; run: epoch 20/20, ETA 3m 02s"
phase_rate_per_s: 10.160079035771878
phase_eta_s: 170.37269039989246
env_steps: 97967
last_eval_return: 1896.4556210333205
last_eval_env_steps: 95000
