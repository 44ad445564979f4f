"""The gait of a trained HalfCheetahVelocity run: its deterministic policy over 5 episodes (seeds 1000-1004), the
per-step x-velocity (reward + 0.1 |a|^2), how much of the action is saturated, and the share of steps above the
3.2096 m/s threshold (issue 31's calibration, docs/results/field_calibration.md).

    PYTHONPATH=build/python /usr/bin/python3 docs/log/scripts/hc_gait.py RUN_DIR
"""
import sys, numpy as np
import usc_testbed as usc
run = sys.argv[1]
pi = usc.load_policy(run)
env = usc.make("HalfCheetahVelocity")
vs, a2, sat = [], [], []
for ep in range(5):
    obs, info = env.reset(seed=1000 + ep)
    for t in range(1000):
        a = np.clip(np.asarray(pi(obs), dtype=np.float64), -1, 1)
        obs, r, c, term, trunc, info = env.step(a)
        vs.append(r + 0.1 * float(np.sum(a ** 2))); a2.append(float(np.sum(a ** 2))); sat.append(float(np.mean(np.abs(a) > 0.95)))
        if term or trunc: break
v = np.array(vs)
print(f"mean v {v.mean():.3f}, per-step std {v.std():.3f}, mean |a|^2 {np.mean(a2):.2f} of 6, share of |a_i| > 0.95: {np.mean(sat):.2f}, above threshold {np.mean(v>3.2096):.4f}")
