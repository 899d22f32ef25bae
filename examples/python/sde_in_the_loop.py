"""An N-SDE in the loop, from Python: fit a small neural SDE on the stochastic CartPole, then roll
it beside the real env from the same start states under the same actions, and plot how the cart
velocity spreads in both (the paper's Fig. 2 question: does the learned noise match the env's?).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/sde_in_the_loop.py

writes runs/python-sde-in-the-loop/ (the fit's run directory, as `ndrl fit-model` makes it) and
sde_in_the_loop.png there. About a minute on one core; --small is the CI's few-second version.
"""
import argparse
import pathlib

import ndrl  # import ndrl before torch (the CLI's matrix kernels, the CLI's numbers)
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--out", default="runs/python-sde-in-the-loop", help="run directory of the fit (default %(default)s)")
parser.add_argument("--small", action="store_true", help="a tiny fit and few paths (seconds; the CI's check)")
parser.add_argument("--seed", type=int, default=0)
args = parser.parse_args()
ndrl.set_threads(1)

# 1. Fit: the CLI's fit-model, its keys as keywords (a reduced CartPole protocol).
budget = {"max_updates": 30, "data": {"train_windows": 200, "val_windows": 50, "gan_windows": 200}} if args.small else \
         {"max_updates": 1500, "data": {"train_windows": 4000, "val_windows": 500, "gan_windows": 4000}}
run_dir = ndrl.fit_model(env="stoch-cartpole", model="sde", out=args.out, seed=args.seed, **budget)
model = ndrl.load_model(run_dir)
print(f"fitted {model} ")

# 2. The same actions in the real env and in the model, each path from a real start state.
episodes, horizon = (8, 20) if args.small else (200, 20)
env = ndrl.make("stoch-cartpole")
actions = np.random.default_rng(args.seed).uniform(-1, 1, (horizon - 1, 1)).astype(np.float32)
real = np.full((episodes, horizon, 4), np.nan, dtype=np.float32)
for e in range(episodes):
    obs, _ = env.reset(seed=args.seed * 100003 + e)
    real[e, 0] = obs
    for t in range(horizon - 1):
        obs, _, terminated, truncated, _ = env.step(actions[t])
        real[e, t + 1] = obs
        if terminated or truncated:
            break

start = torch.from_numpy(real[:, 0].copy())
acts = torch.from_numpy(np.repeat(actions[None], episodes, 0))
gen = torch.Generator().manual_seed(args.seed)
path = model.obs_from_model(model.rollout(model.obs_to_model(start), model.act_to_model(acts), horizon, generator=gen))

# 3. The cart velocity (obs index 1) of both: median and 10-90% band over episodes.
t = np.arange(horizon) * env.dt
fig, ax = plt.subplots(figsize=(5.5, 3.4))
# The real band outlined (dashed), the model's filled, so that both stay readable where they overlap.
lo, mid, hi = np.nanpercentile(real[:, :, 1], [10, 50, 90], axis=0)
ax.plot(t, mid, color="black", label="real env (median)")
ax.plot(t, lo, color="black", ls="--", lw=0.9, label="real env (10% and 90%)")
ax.plot(t, hi, color="black", ls="--", lw=0.9)
lo, mid, hi = np.percentile(path[:, :, 1].numpy(), [10, 50, 90], axis=0)
ax.plot(t, mid, color="tab:orange", label="N-SDE (median)")
ax.fill_between(t, lo, hi, color="tab:orange", alpha=0.25, lw=0, label="N-SDE (10-90%)")
ax.set_xlabel("time (s)")
ax.set_ylabel("cart velocity (m/s)")
ax.set_title(f"stoch-cartpole, {episodes} paths under the same actions (seed {args.seed})", fontsize=9)
ax.legend(fontsize=7)
fig.tight_layout()
figure = pathlib.Path(run_dir) / "sde_in_the_loop.png"
fig.savefig(figure, dpi=130)
spread_real = np.nanstd(real[:, -1, 1])
spread_model = path[:, -1, 1].std().item()
print(f"final cart-velocity std: real {spread_real:.3f}, N-SDE {spread_model:.3f}; figure {figure}")
