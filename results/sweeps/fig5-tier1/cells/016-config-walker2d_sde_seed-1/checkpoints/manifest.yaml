format: 2
epochs_done: 16
state: state-16.pt
models: models-16.pt
model_pool: false
phase: running
