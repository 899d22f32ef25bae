format: 2
epochs_done: 3
state: state-3.pt
models: models-3.pt
model_pool: false
phase: running
