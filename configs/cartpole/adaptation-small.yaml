# A small deterministic adaptation run to try the pipeline (45 minutes here, seed 0, with other jobs
# sharing the 2 cores):
# reduced source budgets, three target pole lengths, 200 evaluation episodes.
#   ndrl run configs/cartpole/adaptation-small.yaml && ndrl plot runs/adaptation-small-0
experiment: cartpole-adaptation
setting: deterministic
seed: 0
pole_lengths: [1.0, 2.0, 3.0]
data: {train_windows: 2560, val_windows: 512, ensemble_transitions: 20000}
ode_fit: {max_epochs: 100, val_every: 20}
ens_fit: {max_epochs: 20}
source_loop: {n_episodes: 60, final_eval_episodes: 100}
target_data: {val_windows: 1000}
eval_episodes: 200
data_efficiency: {pole_length: 3.0, large_windows: 2560}
