format: 2
epochs_done: 0
state: state-0.pt
models: models-0.pt
model_pool: false
phase: running
