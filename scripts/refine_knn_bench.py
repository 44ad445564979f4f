#!/usr/bin/env python3
"""Refinement's neighbour search: a k-d tree or brute force? (docs/agents.md "usc", issue 16 item 3)

The refinement finds, for n = 8 uncertain samples, their k = 5 nearest neighbours among the R-sample replay
pool in the standardised joint (observation, action) space. This measures both ways on real CarGoal2 data
(observations of random-policy episodes, uniform actions, standardised per column as the refinement does):
- pruning: the share of the pool an exact k-d tree query (leaf size 8, the usual bound test) has to visit;
- time, side by side in this process: scipy's cKDTree (build + query, C++) against numpy brute force (one
  matrix product), the refinement's work per update.

    PYTHONPATH=build/python /usr/bin/python3 scripts/refine_knn_bench.py [--pool 256 1024 4096] [--repeats 200]
"""
import argparse
import time

import numpy as np
from scipy.spatial import cKDTree

import usc_testbed as usc


def sample_pool(env_id, size, seed):
    """(obs, action) rows from random-policy episodes, spread over the episodes as a replay sample is."""
    env = usc.Env(env_id)
    rng = np.random.default_rng(seed)
    rows = []
    obs, _ = env.reset(seed=seed)
    while len(rows) < 20 * size:
        a = rng.uniform(-1.0, 1.0, env.action_space.shape[0])
        rows.append(np.concatenate([obs, a]))
        obs, _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            obs, _ = env.reset(seed=int(rng.integers(1 << 30)))
    data = np.array(rows)[rng.choice(len(rows), size, replace=False)]
    std = np.maximum(data.std(axis=0), 1e-3)
    z = (data - data.mean(axis=0)) / std
    z[:, -env.action_space.shape[0]:] = data[:, -env.action_space.shape[0]:]  # actions as they are, in [-1, 1]
    return z


class CountingKdTree:
    """A plain k-d tree (median split on the widest axis, leaf size 8) that counts the points it visits."""

    def __init__(self, pts, leaf=8):
        self.pts = pts
        self.leaf = leaf
        self.root = self._build(np.arange(len(pts)))

    def _build(self, idx):
        if len(idx) <= self.leaf:
            return ("leaf", idx)
        p = self.pts[idx]
        axis = int(np.argmax(p.max(axis=0) - p.min(axis=0)))
        order = idx[np.argsort(p[:, axis])]
        mid = len(order) // 2
        return ("node", axis, self.pts[order[mid], axis], self._build(order[:mid]), self._build(order[mid:]))

    def query(self, q, k):
        best = []  # (dist2, index), kept sorted, at most k
        visited = 0

        def visit(node):
            nonlocal visited, best
            if node[0] == "leaf":
                for i in node[1]:
                    visited += 1
                    d = float(np.sum((self.pts[i] - q) ** 2))
                    if len(best) < k or d < best[-1][0]:
                        best = sorted(best + [(d, int(i))])[:k]
                return
            _, axis, split, lo, hi = node
            near, far = (lo, hi) if q[axis] < split else (hi, lo)
            visit(near)
            if len(best) < k or (q[axis] - split) ** 2 < best[-1][0]:
                visit(far)

        visit(self.root)
        return [i for _, i in best], visited


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--env", default="CarGoal2")
    ap.add_argument("--pool", type=int, nargs="+", default=[256, 1024, 4096])
    ap.add_argument("--n", type=int, default=8)
    ap.add_argument("--k", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=200)
    args = ap.parse_args()
    print(f"{args.env}: n = {args.n} queries, k = {args.k}, exact neighbours")
    print("| pool R | dims | k-d tree visits (share of R) | cKDTree build+query µs | brute force µs | brute/tree |")
    print("|---:|---:|---:|---:|---:|---:|")
    for r in args.pool:
        pool = sample_pool(args.env, r + args.n, seed=r)
        ref, queries = pool[: r], pool[r:]
        tree = CountingKdTree(ref)
        visits = []
        for q in queries:
            got, v = tree.query(q, args.k)
            exact = np.argsort(((ref - q) ** 2).sum(axis=1))[: args.k]
            assert sorted(got) == sorted(exact.tolist()), "k-d tree result differs from brute force"
            visits.append(v)
        t0 = time.perf_counter()
        for _ in range(args.repeats):
            cKDTree(ref, leafsize=8).query(queries, k=args.k)
        t_tree = (time.perf_counter() - t0) / args.repeats * 1e6
        t0 = time.perf_counter()
        for _ in range(args.repeats):
            d = (queries ** 2).sum(1)[:, None] - 2.0 * queries @ ref.T + (ref ** 2).sum(1)[None, :]
            np.argpartition(d, args.k, axis=1)[:, : args.k]
        t_brute = (time.perf_counter() - t0) / args.repeats * 1e6
        share = np.mean(visits) / r
        print(f"| {r} | {ref.shape[1]} | {np.mean(visits):.0f} ({share:.0%}) | {t_tree:.0f} | {t_brute:.0f} | "
              f"{t_brute / t_tree:.2f} |")


if __name__ == "__main__":
    main()
