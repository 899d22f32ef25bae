# The paper's deterministic adaptation experiment (Section 3.3, Fig. 4a) at its full budget:
# source SAC and models on det-cartpole (pole length 1), then for each target pole length
# 1.0, 1.2, ..., 3.2 on det-cartpole-varlen: the non-adapted source policy, the N-ODE- and
# ensemble-adapted policies (2k target transitions, 10k inverse-model steps) and SAC from
# scratch on the same 2k; 1,000 evaluation episodes each.
#   for s in 0 1 2 3; do ndrl run configs/cartpole/adaptation-det.yaml seed=$s; done
#   ndrl plot runs/adaptation-det-{0,1,2,3}
experiment: cartpole-adaptation
setting: deterministic
seed: 0
