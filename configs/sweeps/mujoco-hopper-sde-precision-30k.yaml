# Issue 23's bf16 check: the stochastic hopper (fluid density 1) with MPC over an N-SDE at 30k
# counted env steps (6 epochs of 5,000), planning in f32 and in bf16, 2 seeds each. The bf16
# cells also plan every step in f32 on the same draws (planning.compare_f32) and log how often
# both pick the same candidate (plan/bf16_same_choice) and the f32 value bf16's pick loses
# (plan/bf16_value_lost); their executed plans are bf16's alone.
#   ndrl sweep configs/sweeps/mujoco-hopper-sde-precision-30k.yaml --jobs 2
base: configs/mujoco/hopper/sde.yaml
overrides: {epochs: 6, env.fluid_density: 1, planning.compare_f32: true}
grid:
  planning.precision: [f32, bf16]
  seed: [0, 1]
resources: {cpus: 1, mem: 4G, time: "12:00:00", max_parallel: 8}
