# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier2/configs/lsde.yaml
seed: 0
state: running
pid: 28451
host: vm
started_utc: 2026-12-18T20:06:13Z
updated_utc: 2026-12-18T20:47:03Z
updated_unix: 1797626823
run_unit: epoch
run_total: 20
run_done: 7.0717999999999996
run_rate_per_s: 0.002903966090840638
run_eta_s: 4451.911487801689
run_eta_estimate: false
phase: epoch 8/20 env steps
phase_done: 359
phase_total: 5000
phase_unit: steps
phase_line: "epoch 8/20 env steps: 359/5000 steps (7%), 17.9 steps/s, elapsed 20s, ETA 4m 20s; run: epoch 8/20, ETA 1h 14m"
phase_rate_per_s: 17.852799972623107
phase_eta_s: 259.95922248145251
env_steps: 35000
last_eval_return: 47.446521903670074
last_eval_env_steps: 35000
