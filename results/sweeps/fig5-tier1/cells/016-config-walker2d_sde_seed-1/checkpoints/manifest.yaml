format: 2
epochs_done: 13
state: state-13.pt
models: models-13.pt
model_pool: false
phase: running
