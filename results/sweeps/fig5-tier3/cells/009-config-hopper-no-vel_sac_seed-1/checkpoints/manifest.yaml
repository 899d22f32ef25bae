format: 2
epochs_done: 1
state: state-1.pt
model_pool: false
phase: running
