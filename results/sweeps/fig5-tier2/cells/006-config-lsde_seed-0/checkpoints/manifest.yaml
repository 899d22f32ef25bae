format: 2
epochs_done: 9
state: state-9.pt
models: models-9.pt
model_pool: false
phase: running
