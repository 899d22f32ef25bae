format: 2
epochs_done: 14
state: state-14.pt
models: models-14.pt
model_pool: false
phase: running
