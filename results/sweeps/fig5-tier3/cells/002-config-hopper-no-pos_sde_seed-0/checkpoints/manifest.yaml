format: 2
epochs_done: 6
state: state-6.pt
models: models-6.pt
model_pool: false
phase: running
