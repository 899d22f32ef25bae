format: 2
epochs_done: 4
state: state-4.pt
models: models-4.pt
model_pool: false
phase: running
