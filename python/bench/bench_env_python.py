#!/usr/bin/env python3
"""Env steps per second from Python next to the C++ figure, in one run (docs/benchmarks.md):

  1. `usc bench env --env ID` : one C++ env, one thread, random actions (the reference);
  2. usc_testbed.Env.step     : the same single env stepped from a Python loop;
  3. usc_testbed.VectorEnv(ID, N).step from a Python loop (N envs on the C++ thread pool).

The per-step overhead of Python is 1 / rate(2) - 1 / rate(1). Actions are drawn beforehand (numpy),
so the loops time the module, not the random numbers.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_env_python.py --usc build/usc
"""

import argparse
import json
import os
import subprocess
import time

import numpy as np

import usc_testbed as usc


def single_env_rate(env_id, steps, seed):
    env = usc.make(env_id)
    actions = np.random.default_rng(seed).uniform(-1, 1, size=(4096,) + env.action_space.shape)
    env.reset(seed=seed)
    for k in range(200):  # warm-up, as the C++ bench does
        env.step(actions[k])
        if env.needs_reset:
            env.reset()
    t0 = time.perf_counter()
    for k in range(steps):
        out = env.step(actions[k & 4095])
        if out[3] or out[4]:
            env.reset()
    return steps / (time.perf_counter() - t0)


def vector_env_rate(env_id, num_envs, calls, seed, threads):
    vec = usc.VectorEnv(env_id, num_envs, seed=seed, num_threads=threads)
    actions = np.random.default_rng(seed).uniform(-1, 1, size=(256,) + vec.action_space.shape)
    vec.reset()
    for k in range(50):
        vec.step(actions[k & 255])
    t0 = time.perf_counter()
    for k in range(calls):
        vec.step(actions[k & 255])
    return calls * num_envs / (time.perf_counter() - t0), vec.num_threads


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--env", default="CarGoal2")
    p.add_argument("--num-envs", type=int, default=8)
    p.add_argument("--steps", type=int, default=100_000, help="env steps per measurement")
    p.add_argument("--threads", type=int, default=0, help="VectorEnv threads (0 = one per core)")
    p.add_argument("--usc", default=os.path.join(os.path.dirname(__file__), "..", "..", "build", "usc"))
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()

    cli = subprocess.run([args.usc, "bench", "env", "--env", args.env, "--steps", str(args.steps), "--json"],
                         capture_output=True, text=True, check=True)
    cpp = json.loads(cli.stdout.strip().splitlines()[-1])["env_steps_per_s"]
    py1 = single_env_rate(args.env, args.steps, args.seed)
    vec, threads = vector_env_rate(args.env, args.num_envs, max(1, args.steps // args.num_envs), args.seed, args.threads)
    overhead_us = (1.0 / py1 - 1.0 / cpp) * 1e6
    print(f"| what | env steps/s | vs C++ single env |")
    print(f"|---|---:|---:|")
    print(f"| `usc bench env --env {args.env}` (C++, 1 thread) | {cpp:,.0f} | 100 % |")
    print(f"| `Env.step` from Python (1 env) | {py1:,.0f} | {100 * py1 / cpp:.0f} % |")
    print(f"| `VectorEnv(\"{args.env}\", {args.num_envs}).step` from Python ({threads} thread{'s' if threads > 1 else ''}) | {vec:,.0f} | "
          f"{100 * vec / cpp:.0f} % |")
    print(f"Python cost of one Env.step: {overhead_us:.2f} us ({1e6 / py1:.1f} us per step in all, "
          f"{1e6 / cpp:.1f} us in C++)")
    print(json.dumps({"env": args.env, "cpp_env_steps_per_s": cpp, "python_env_steps_per_s": py1,
                      "vector_env_steps_per_s": vec, "num_envs": args.num_envs, "threads": threads,
                      "python_overhead_us_per_step": overhead_us}))


if __name__ == "__main__":
    main()
