format: 2
epochs_done: 7
state: state-7.pt
models: models-7.pt
model_pool: false
phase: running
