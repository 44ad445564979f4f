#!/usr/bin/env bash
# Sweep overhead: the same items run by `usc sweep run --jobs 1` and by hand (`usc train` + `usc eval`,
# one after another), alternated ROUNDS times so that machine load drifts into both alike.
# Prints the wall time of each and the ratio (docs/benchmarks.md):
#   scripts/bench_sweep.sh [path/to/usc] [rounds] [steps]
set -euo pipefail
USC="$(realpath "${1:-build/usc}")"
ROUNDS="${2:-2}"
STEPS="${3:-20000}"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
cat > "$T/grid.yaml" <<EOF
name: overhead
envs: [CarGoal1]
agents: [sc, usc]
seeds: [0, 1]
steps: $STEPS
eval: {episodes: 5}
EOF
now() { date +%s.%N; }
sweep_s=0
hand_s=0
for r in $(seq "$ROUNDS"); do
  rm -rf "$T/sw" "$T/hand"
  "$USC" sweep plan "$T/grid.yaml" --out "$T/sw" > /dev/null
  t0=$(now)
  "$USC" sweep run "$T/sw" --jobs 1 > /dev/null
  t1=$(now)
  mkdir -p "$T/hand"
  for agent in sc usc; do
    for seed in 0 1; do
      "$USC" train --env CarGoal1 --agent "$agent" --seed "$seed" --steps "$STEPS" --out "$T/hand/$agent-$seed" \
        --set train.progress=none > /dev/null
      "$USC" eval --run "$T/hand/$agent-$seed" --episodes 5 > /dev/null
    done
  done
  t2=$(now)
  s=$(awk "BEGIN{print $t1 - $t0}"); h=$(awk "BEGIN{print $t2 - $t1}")
  printf 'round %d: sweep %.2f s, by hand %.2f s\n' "$r" "$s" "$h"
  sweep_s=$(awk "BEGIN{print $sweep_s + $s}"); hand_s=$(awk "BEGIN{print $hand_s + $h}")
done
printf '{"items": 4, "steps": %d, "rounds": %d, "sweep_s": %.2f, "hand_s": %.2f, "overhead_percent": %.2f}\n' \
  "$STEPS" "$ROUNDS" "$sweep_s" "$hand_s" "$(awk "BEGIN{print 100 * ($sweep_s - $hand_s) / $hand_s}")"
