# What this run's process last said of itself; `ndrl status DIR` reads it.
experiment: mujoco-planning
config: /root/.local/state/ndrl/sweeps/fig5-tier3/configs/hopper-no-pos/mbpo.yaml
seed: 0
state: running
pid: 25463
host: vm
started_utc: 2026-12-18T19:05:32Z
updated_utc: 2026-12-18T20:46:59Z
updated_unix: 1797626819
run_unit: epoch
run_total: 20
run_done: 7.5
run_rate_per_s: 0.0011426003159313626
run_eta_s: 10939.958466413456
run_eta_estimate: false
phase: ensemble fit
phase_done: 19
phase_total: 0
phase_unit: epochs
phase_line: "ensemble fit: 19 epochs (until it stops improving), 0.584 epochs/s, elapsed 33s; run: epoch 8/20, ETA 3h 02m"
phase_rate_per_s: 0.5839405473075987
env_steps: 37393
last_eval_return: 1311.7145637088686
last_eval_env_steps: 35000
