format: 2
epochs_done: 19
state: state-19.pt
models: models-19.pt
model_pool: false
phase: running
