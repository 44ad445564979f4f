#!/usr/bin/env bash
# One agent update per agent at the two reference sizes (obs 72, act 2, batch 256, one thread), as a
# markdown table of wall and CPU ms with usc/sc ratios (docs/benchmarks.md, "Agent updates").
# Usage: scripts/bench_updates.sh [SECONDS per figure, default 3]. Needs build/usc (or USC=path), python3.
set -euo pipefail
cd "$(dirname "$0")/.."
USC=${USC:-build/usc}
SECONDS_EACH=${1:-3}
OUT=$(mktemp)
trap 'rm -f "$OUT"' EXIT
for h in 64,64 256,256; do
  for a in ddpg sc csc usc-nr usc; do
    echo "$a $h $($USC bench update --agent $a --hidden $h --batch 256 --obs 72 --act 2 --seconds "$SECONDS_EACH" --json | tail -1)" >> "$OUT"
  done
done
python3 - "$OUT" <<'PY'
import json, sys
rows = {}
for line in open(sys.argv[1]):
    a, h, js = line.split(" ", 2)
    rows[(a, h)] = json.loads(js)
print("| agent | 64×64 wall ms | 64×64 CPU ms | 256×256 wall ms | 256×256 CPU ms |")
print("|---|---|---|---|---|")
for a in ["ddpg", "sc", "csc", "usc-nr", "usc"]:
    cells = []
    for h in ["64,64", "256,256"]:
        r = rows[(a, h)]
        cells += [f"{r['ms_per_update']:.3f}", f"{r['cpu_ms_per_update']:.3f}"]
    print(f"| {a} | " + " | ".join(cells) + " |")
for h in ["64,64", "256,256"]:
    sc, usc = rows[("sc", h)], rows[("usc", h)]
    print(f"usc/sc at {h}: wall {usc['ms_per_update'] / sc['ms_per_update']:.2f}, "
          f"CPU {usc['cpu_ms_per_update'] / sc['cpu_ms_per_update']:.2f}")
PY
