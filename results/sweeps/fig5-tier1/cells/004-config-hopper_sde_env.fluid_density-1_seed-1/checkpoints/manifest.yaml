epochs_done: 15
state: state-15.pt
models: models-15.pt
model_pool: false
phase: running
