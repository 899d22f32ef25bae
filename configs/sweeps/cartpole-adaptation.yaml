# The paper's adaptation grid (Fig. 4a-b): the deterministic and stochastic source settings, each
# adapted to the target pole lengths its config lists, over seeds 0-3. curves.csv holds each
# policy's return against the pole length (mean +- std across seeds).
grid:
  config: [configs/cartpole/adaptation-det.yaml, configs/cartpole/adaptation-stoch.yaml]
  seed: [0, 1, 2, 3]
resources: {cpus: 1, mem: 4G, time: "24:00:00", max_parallel: 8}
