format: 2
epochs_done: 20
state: state-20.pt
models: models-20.pt
model_pool: true
phase: done
