#!/usr/bin/env bash
# End-to-end training throughput per agent on CarGoal1 at the default network size (64x64, batch
# 256, one update per env step) and the loop's own share of the time (docs/benchmarks.md).
# Usage: scripts/bench_train.sh [STEPS] (default 6000; the first 2000 steps are warm-up and excluded
# from the steady rate). Needs build/usc (or USC=path) and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
USC=${USC:-build/usc}
STEPS=${1:-6000}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for a in ddpg sc csc usc-nr usc; do
  $USC train --env CarGoal1 --agent $a --steps "$STEPS" --seed 0 --out "$OUT/$a" \
    --set agent.warmup_steps=1000 --set agent.update_after=1000 --set train.eval_episodes=0 \
    --set train.checkpoint_every=0 --set train.log_every=1000 --set train.progress=none --json | tail -1 > "$OUT/$a.json"
  python3 - "$OUT" "$a" <<'PY'
import json, sys
out, a = sys.argv[1], sys.argv[2]
f = json.load(open(f"{out}/{a}.json"))
rows = [json.loads(l) for l in open(f"{out}/{a}/metrics.jsonl")]
steady = [r["steps_per_s"] for r in rows if r["step"] > 2000]
t = f["time_s"]; tot = sum(t.values())
print(f"{a:7s} steady {sum(steady)/len(steady):7.1f} env steps/s   end-to-end {f['env_steps_per_s']:7.1f}   "
      f"loop {f['loop_overhead_percent']:.3f}%   env {100*t['env']/tot:.1f}%   act {100*t['agent_act']/tot:.1f}%   "
      f"update {100*t['agent_update']/tot:.1f}%   checkpoint {100*t['checkpoint']/tot:.1f}%")
PY
done
