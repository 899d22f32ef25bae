# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sac.yaml
seed: 0
state: running
pid: 32206
host: vm
started_utc: 2026-12-18T00:39:26Z
updated_utc: 2026-12-18T00:39:26Z
updated_unix: 1797554366
run_unit: epoch
run_total: 20
run_done: 0
run_rate_per_s: 0
run_eta_estimate: true
