# The paper's policies-in-learned-models grid (Fig. 3c): SAC in the real env (oracle) and inside
# the N-ODE, N-SDE and ensemble, over seeds 0-3; summary.csv gives each policy's real-env return
# across seeds (mean, std, IQM with a bootstrap interval).
base: configs/cartpole/policy-in-model.yaml
grid:
  seed: [0, 1, 2, 3]
resources: {cpus: 1, mem: 4G, time: "24:00:00", max_parallel: 8}
