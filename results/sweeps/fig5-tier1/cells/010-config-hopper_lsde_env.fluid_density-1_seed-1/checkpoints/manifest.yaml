format: 2
epochs_done: 2
state: state-2.pt
models: models-2.pt
model_pool: false
phase: running
