format: 2
epochs_done: 5
state: state-5.pt
models: models-5.pt
model_pool: true
phase: running
