# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: runs/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 1
state: running
pid: 32747
host: vm
started_utc: 2026-12-18T03:39:13Z
updated_utc: 2026-12-18T03:45:50Z
updated_unix: 1797565550
run_unit: epoch
run_total: 20
run_done: 17.742000000000001
run_rate_per_s: 0.0043894907602457971
run_eta_s: 514.41046885209948
run_eta_estimate: false
phase: epoch 18/20 env steps
phase_done: 3710
phase_total: 5000
phase_unit: steps
phase_line: "epoch 18/20 env steps: 3710/5000 steps (74%), 21.8 steps/s, elapsed 2m 50s, ETA 59s; run: epoch 18/20, ETA 8m 34s"
phase_rate_per_s: 21.772714500264307
phase_eta_s: 59.248468994729173
env_steps: 88619
last_eval_return: 891.80724914402265
last_eval_env_steps: 85000
