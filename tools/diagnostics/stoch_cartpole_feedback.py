"""How long can simple state feedback balance the stochastic CartPole of the paper's Fig. 3
(force 20, cart-force noise std 12; envs-and-cartpole.md 1.1.3)? A yardstick for the SAC oracle.

Random search over linear gains a = clip(K s, -1, 1), then the best re-evaluated on 300 fresh
episodes.  Run: /usr/bin/python3 tools/diagnostics/stoch_cartpole_feedback.py
"""
import numpy as np
def run(K, force=20.0, sigma=12.0, episodes=300, seed=0):
    rng = np.random.default_rng(seed)
    g, mc, mp, l, tau = 9.8, 1.0, 0.1, 0.5, 0.02
    M = mc + mp; pml = mp * l; thr = 12 * 2 * np.pi / 360
    lens = []
    for _ in range(episodes):
        x, xd, th, thd = rng.uniform(-0.05, 0.05, 4)
        for t in range(500):
            a = np.clip(K @ np.array([x, xd, th, thd]), -1, 1)
            F = force * (1 if a >= 0 else -1) * np.clip(abs(a), 0.5, 1.0)
            c, s = np.cos(th), np.sin(th)
            temp = (F + pml * thd**2 * s) / M
            tha = (g * s - c * temp) / (l * (4/3 - mp * c**2 / M))
            xa = temp - pml * tha * c / M + sigma * rng.standard_normal() / M
            x, xd, th, thd = x + tau*xd, xd + tau*xa, th + tau*thd, thd + tau*tha
            if abs(x) > 2.4 or abs(th) > thr: break
        lens.append(t + 1)
    return np.mean(lens)
best = (0, None)
rng = np.random.default_rng(1)
for trial in range(300):
    K = rng.normal(0, 1, 4) * np.array([1, 2, 20, 5])
    r = run(K, episodes=20, seed=trial)
    if r > best[0]: best = (r, K)
print("best random-search feedback (20 ep):", best)
print("re-evaluated on 300 episodes:", run(best[1], episodes=300, seed=999))
for K in [np.array([1, 2, 30, 5]), np.array([0.5, 1, 20, 3]), np.array([2, 3, 40, 8])]:
    print(K, run(K, episodes=200, seed=5))
