# The paper's MuJoCo grid (Fig. 5): 9 env settings x 6 methods x 5 seeds = 270 runs of 500k
# counted env steps each. curves.csv holds each (setting, method)'s learning curve (mean +- std
# across seeds); summary.csv the final return's IQM with a bootstrap interval.
#   ndrl sweep configs/sweeps/mujoco.yaml --launcher slurm
grid:
  config:
    - configs/mujoco/swimmer/sac.yaml
    - configs/mujoco/swimmer/ode.yaml
    - configs/mujoco/swimmer/sde.yaml
    - configs/mujoco/swimmer/lode.yaml
    - configs/mujoco/swimmer/lsde.yaml
    - configs/mujoco/swimmer/mbpo.yaml
    - configs/mujoco/swimmer-no-pos/sac.yaml
    - configs/mujoco/swimmer-no-pos/ode.yaml
    - configs/mujoco/swimmer-no-pos/sde.yaml
    - configs/mujoco/swimmer-no-pos/lode.yaml
    - configs/mujoco/swimmer-no-pos/lsde.yaml
    - configs/mujoco/swimmer-no-pos/mbpo.yaml
    - configs/mujoco/swimmer-no-vel/sac.yaml
    - configs/mujoco/swimmer-no-vel/ode.yaml
    - configs/mujoco/swimmer-no-vel/sde.yaml
    - configs/mujoco/swimmer-no-vel/lode.yaml
    - configs/mujoco/swimmer-no-vel/lsde.yaml
    - configs/mujoco/swimmer-no-vel/mbpo.yaml
    - configs/mujoco/hopper/sac.yaml
    - configs/mujoco/hopper/ode.yaml
    - configs/mujoco/hopper/sde.yaml
    - configs/mujoco/hopper/lode.yaml
    - configs/mujoco/hopper/lsde.yaml
    - configs/mujoco/hopper/mbpo.yaml
    - configs/mujoco/hopper-no-pos/sac.yaml
    - configs/mujoco/hopper-no-pos/ode.yaml
    - configs/mujoco/hopper-no-pos/sde.yaml
    - configs/mujoco/hopper-no-pos/lode.yaml
    - configs/mujoco/hopper-no-pos/lsde.yaml
    - configs/mujoco/hopper-no-pos/mbpo.yaml
    - configs/mujoco/hopper-no-vel/sac.yaml
    - configs/mujoco/hopper-no-vel/ode.yaml
    - configs/mujoco/hopper-no-vel/sde.yaml
    - configs/mujoco/hopper-no-vel/lode.yaml
    - configs/mujoco/hopper-no-vel/lsde.yaml
    - configs/mujoco/hopper-no-vel/mbpo.yaml
    - configs/mujoco/walker2d/sac.yaml
    - configs/mujoco/walker2d/ode.yaml
    - configs/mujoco/walker2d/sde.yaml
    - configs/mujoco/walker2d/lode.yaml
    - configs/mujoco/walker2d/lsde.yaml
    - configs/mujoco/walker2d/mbpo.yaml
    - configs/mujoco/walker2d-no-pos/sac.yaml
    - configs/mujoco/walker2d-no-pos/ode.yaml
    - configs/mujoco/walker2d-no-pos/sde.yaml
    - configs/mujoco/walker2d-no-pos/lode.yaml
    - configs/mujoco/walker2d-no-pos/lsde.yaml
    - configs/mujoco/walker2d-no-pos/mbpo.yaml
    - configs/mujoco/walker2d-no-vel/sac.yaml
    - configs/mujoco/walker2d-no-vel/ode.yaml
    - configs/mujoco/walker2d-no-vel/sde.yaml
    - configs/mujoco/walker2d-no-vel/lode.yaml
    - configs/mujoco/walker2d-no-vel/lsde.yaml
    - configs/mujoco/walker2d-no-vel/mbpo.yaml
  seed: [0, 1, 2, 3, 4]
resources: {cpus: 2, mem: 8G, time: "72:00:00", max_parallel: 64}
