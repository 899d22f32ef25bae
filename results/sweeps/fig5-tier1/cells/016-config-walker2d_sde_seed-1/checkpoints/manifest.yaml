format: 2
epochs_done: 17
state: state-17.pt
models: models-17.pt
model_pool: false
phase: running
