format: 2
epochs_done: 8
state: state-8.pt
models: models-8.pt
model_pool: true
phase: running
