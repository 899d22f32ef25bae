# A small transition-modelling sweep to try locally: the quick-start budget over 4 seeds,
# two cells at a time on 2 cores.
#   ndrl sweep configs/sweeps/cartpole-transition-small.yaml
#   ndrl plot runs/sweeps/cartpole-transition-small
base: configs/cartpole/transition-small.yaml
grid:
  seed: [0, 1, 2, 3]
resources: {cpus: 1, mem: 2G, time: "01:00:00", max_parallel: 4}
