#!/usr/bin/env bash
# The main job on its embedded default: installs missing dependencies, builds, trains USC on
# CarGoal1 with the built-in config, evaluates it, and writes the learning curve and the
# ground-truth and predicted cost maps with their metrics into results/main/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-results/main}"
STEPS="${USC_MAIN_STEPS:-60000}"
SEED="${USC_MAIN_SEED:-0}"
./scripts/install_deps.sh
./scripts/build.sh
USC=build/usc
RUN="$OUT/usc-CarGoal1-s$SEED"
mkdir -p "$OUT"
echo "== envs"
$USC list
echo "== training USC on CarGoal1 for $STEPS env steps (seed $SEED) -> $RUN"
$USC train --env CarGoal1 --agent usc --steps "$STEPS" --seed "$SEED" --out "$RUN" --force
echo "== evaluation (10 deterministic episodes)"
$USC eval --run "$RUN" --episodes 10 --json | tee "$OUT/eval.txt"
echo "== learning curve"
$USC plot --runs "$RUN" --out "$OUT/learning_curve.png"
echo "== cost maps (ground truth vs the trained cost critic)"
$USC costmap --run "$RUN" --out "$OUT/costmap"
echo
echo "Results are in $OUT/:"
echo "  $RUN/            run folder (progress.csv, metrics.jsonl, config.json, final.json, checkpoints/)"
echo "  $OUT/eval.txt         evaluation return and cost (mean ± std)"
echo "  $OUT/learning_curve.png"
echo "  $OUT/costmap/         ground-truth and predicted cost maps (PNG), side-by-side figure, metrics.json"
