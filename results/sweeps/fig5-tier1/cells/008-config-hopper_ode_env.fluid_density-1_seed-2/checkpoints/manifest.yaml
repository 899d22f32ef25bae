format: 2
epochs_done: 12
state: state-12.pt
models: models-12.pt
model_pool: false
phase: running
