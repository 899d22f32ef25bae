# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: results/sweeps/fig5-tier1/configs/walker2d/sde.yaml
seed: 1
state: running
pid: 12838
host: vm
started_utc: 2026-12-18T01:54:02Z
updated_utc: 2026-12-18T02:57:25Z
updated_unix: 1797562645
run_unit: epoch
run_total: 20
run_done: 13.8474
run_rate_per_s: 0.0036423484915534118
run_eta_s: 1689.184880103551
run_eta_estimate: false
phase: epoch 14/20 env steps
phase_done: 4237
phase_total: 5000
phase_unit: steps
phase_line: "epoch 14/20 env steps: 4237/5000 steps (85%), 24.9 steps/s, elapsed 2m 50s, ETA 31s; run: epoch 14/20, ETA 28m 09s"
phase_rate_per_s: 24.881194261559298
phase_eta_s: 30.665730590706097
env_steps: 69075
last_eval_return: 806.50156179121097
last_eval_env_steps: 65000
