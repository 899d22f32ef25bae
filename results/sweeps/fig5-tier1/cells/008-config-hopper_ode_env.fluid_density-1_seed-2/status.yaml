# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/hopper/ode.yaml
seed: 2
state: running
pid: 30880
host: vm
started_utc: 2026-12-18T00:18:13Z
updated_utc: 2026-12-18T01:02:39Z
updated_unix: 1797555759
run_unit: epoch
run_total: 20
run_done: 8.6013999999999999
run_rate_per_s: 0.0028514322478194461
run_eta_s: 3997.4998559817664
run_eta_estimate: false
phase: epoch 9/20 env steps
phase_done: 3007
phase_total: 5000
phase_unit: steps
phase_line: "epoch 9/20 env steps: 3007/5000 steps (60%), 5.89 steps/s, elapsed 8m 31s, ETA 5m 39s; run: epoch 9/20, ETA 1h 06m"
phase_rate_per_s: 5.8860967544839298
phase_eta_s: 338.5945021175138
env_steps: 42828
last_eval_return: 327.49413413278506
last_eval_env_steps: 40000
