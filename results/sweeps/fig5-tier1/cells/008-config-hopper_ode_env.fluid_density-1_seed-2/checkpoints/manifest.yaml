format: 2
epochs_done: 10
state: state-10.pt
models: models-10.pt
model_pool: false
phase: running
