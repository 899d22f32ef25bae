# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 0
state: running
pid: 29235
host: vm
started_utc: 2026-12-17T21:53:15Z
updated_utc: 2026-12-17T22:07:13Z
updated_unix: 1797545233
run_unit: epoch
run_total: 20
run_done: 3.4506000000000001
run_rate_per_s: 0.0041193049491007275
run_eta_s: 4017.5224229545925
run_eta_estimate: false
phase: epoch 4/20 env steps
phase_done: 2253
phase_total: 5000
phase_unit: steps
phase_line: "epoch 4/20 env steps: 2253/5000 steps (45%), 18.0 steps/s, elapsed 2m 05s, ETA 2m 32s; run: epoch 4/20, ETA 1h 06m"
phase_rate_per_s: 18.014145530875954
phase_eta_s: 152.49127388760607
env_steps: 17231
last_eval_return: 203.10093744980125
last_eval_env_steps: 15000
