#!/usr/bin/env bash
# Two builds side by side in one run: CarGoal2 env steps/s and the sc / usc update times (64x64 and
# 256x256, CPU ms), alternating old and new ROUNDS times so that machine load falls on both alike.
# Prints one line per figure with the median of each build and the new/old ratio (docs/benchmarks.md).
#   scripts/bench_compare.sh OLD_USC NEW_USC [rounds]
set -euo pipefail
OLD="$1"
NEW="$2"
ROUNDS="${3:-3}"
T="$(mktemp)"
trap 'rm -f "$T"' EXIT
field() { sed -n "s/.*\"$1\":\([0-9.e+-]*\).*/\1/p"; }
for r in $(seq "$ROUNDS"); do
  for which in old new; do
    exe=$OLD; [ "$which" = new ] && exe=$NEW
    echo "$which env $("$exe" bench env --env CarGoal2 --steps 200000 --json | tail -1 | field env_steps_per_s)" >> "$T"
    for a in sc usc; do
      for h in 64,64 256,256; do
        echo "$which $a-$h $("$exe" bench update --agent $a --hidden $h --seconds 2 --json | tail -1 | field cpu_ms_per_update)" >> "$T"
      done
    done
  done
done
awk '
  { v[$1 " " $2] = v[$1 " " $2] " " $3; keys[$2] = 1 }
  function median(s,   a, n, i, j, t) {
    n = split(s, a, " ")
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] + 0 < a[i] + 0) { t = a[i]; a[i] = a[j]; a[j] = t }
    return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
  }
  END {
    printf "%-14s %14s %14s %10s\n", "figure", "old (median)", "new (median)", "new/old"
    for (k in keys) {
      o = median(v["old " k]); n = median(v["new " k])
      printf "%-14s %14.4g %14.4g %10.3f\n", (k == "env" ? "env steps/s" : k " ms"), o, n, n / o
    }
  }' "$T"
