format: 2
epochs_done: 11
state: state-11.pt
models: models-11.pt
model_pool: false
phase: running
