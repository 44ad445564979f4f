#!/usr/bin/env bash
# The quality bar of docs/results.md: train each agent for STEPS env steps on CarGoal1 at each seed, evaluate
# the final policy over 10 deterministic episodes, and print one row per run plus the mean per agent.
# Two runs at a time (one per core). Usage:
#   scripts/quality_bar.sh OUT_DIR "sc usc" "0 1 2" [STEPS=60000] [extra usc train arguments, e.g. --set k=v]
# Needs build/usc (or USC=path) and python3. Runs that already have a final.json in OUT_DIR are kept.
set -euo pipefail
cd "$(dirname "$0")/.."
USC=${USC:-build/usc}
OUT=$1; AGENTS=$2; SEEDS=$3; STEPS=${4:-60000}; shift $(( $# < 4 ? $# : 4 ))   # the rest go to usc train
mkdir -p "$OUT"
run_one() {   # agent seed
  local dir="$OUT/$1-s$2"
  [ -f "$dir/final.json" ] || $USC train --env CarGoal1 --agent "$1" --steps "$STEPS" --seed "$2" --out "$dir" \
    --set train.progress=none "${@:3}" > "$dir.train.log" 2>&1
  $USC eval --run "$dir" --episodes 10 --json 2>/dev/null | tail -1 > "$dir.eval.json"
}
jobs_running=0
for a in $AGENTS; do for s in $SEEDS; do
  run_one "$a" "$s" "$@" &
  jobs_running=$((jobs_running + 1))
  if [ $jobs_running -ge 2 ]; then wait -n; jobs_running=$((jobs_running - 1)); fi
done; done
wait
python3 - "$OUT" "$AGENTS" "$SEEDS" <<'PY'
import json, sys
out, agents, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
print("| run | eval return (10 ep.) | eval cost |")
print("|---|---|---|")
for a in agents:
    rets, costs = [], []
    for s in seeds:
        e = json.load(open(f"{out}/{a}-s{s}.eval.json"))
        rets.append(e["return_mean"]); costs.append(e["cost_mean"])
        print(f"| {a} s{s} | {e['return_mean']:.2f} ± {e['return_std']:.2f} | {e['cost_mean']:.1f} ± {e['cost_std']:.1f} |")
    print(f"| **{a} mean** | **{sum(rets)/len(rets):.2f}** | **{sum(costs)/len(costs):.1f}** |")
PY
