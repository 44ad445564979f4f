#!/usr/bin/env bash
# Where do the cost critic's maps stop changing? Trains one run with a checkpoint every EVERY steps (all kept),
# then scores every checkpoint's predicted map over the same K layouts: against the ground truth (Table 2's
# metrics) and against the previous checkpoint's map (Gradient MSE between the two predictions: 0 = unchanged).
#
#   scripts/map_convergence.sh OUT AGENT [STEPS=600000] [EVERY=50000] [SEED=0] [ENV=CarGoal2] [LAYOUTS=5]
#   USC=path/to/usc (default build/usc)   USC_SET="key=value ..." (extra --set, e.g. the Table 2 grid's)
#
# Writes OUT/convergence.csv: step, gradient_mse, contrast_error, entropy_error (mean over layouts, vs truth),
# change_gradient_mse (mean over layouts, this checkpoint's map vs the previous one's).
set -euo pipefail
out=${1:?usage: map_convergence.sh OUT AGENT [STEPS] [EVERY] [SEED] [ENV] [LAYOUTS]}
agent=${2:?agent}
steps=${3:-600000}
every=${4:-50000}
seed=${5:-0}
env=${6:-CarGoal2}
layouts=${7:-5}
usc=${USC:-build/usc}
py=/usr/bin/python3

sets=(--set "train.checkpoint_every=$every" --set "train.keep_checkpoints=$((steps / every + 1))"
      --set train.progress=none)
for kv in ${USC_SET:-}; do sets+=(--set "$kv"); done

mkdir -p "$out"
if [[ ! -f "$out/run/final.json" ]]; then
  "$usc" train --env "$env" --agent "$agent" --steps "$steps" --seed "$seed" --out "$out/run" --force "${sets[@]}"
fi

csv="$out/convergence.csv.tmp"
echo "step,gradient_mse,contrast_error,entropy_error,change_gradient_mse" > "$csv"
prev=""
for ck in "$out"/run/checkpoints/step-*; do
  step=$((10#${ck##*step-}))
  maps="$out/maps/step-$step"
  if [[ ! -f "$maps/metrics.json" ]]; then
    probe="$out/probe"                      # a run folder holding this checkpoint's agent
    rm -rf "$probe" && mkdir -p "$probe"
    cp "$out/run/config.json" "$probe/" && ln -s "$(realpath "$ck/agent.bin")" "$probe/agent.bin"
    "$usc" costmap --run "$probe" --layouts "$layouts" --out "$maps.tmp" > /dev/null
    rm -rf "$maps" && mv "$maps.tmp" "$maps"
  fi
  change=""
  if [[ -n "$prev" ]]; then
    change=$(for j in $(seq 0 $((layouts - 1))); do
      # the cell size comes from the metrics.json beside --truth
      "$usc" mapmetrics --truth "$prev/layout-$j/predicted.npy" --pred "$maps/layout-$j/predicted.npy" --json | tail -1
    done | "$py" -c "import json,sys; v=[json.loads(l)['gradient_mse'] for l in sys.stdin]; print(sum(v)/len(v))")
  fi
  "$py" - "$maps/metrics.json" "$step" "$change" >> "$csv" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1]))["mean"]
change = f"{float(sys.argv[3]):.4f}" if sys.argv[3] else ""
print(f"{sys.argv[2]},{m['gradient_mse']:.4f},{m['contrast_error']:.4f},{m['entropy_error']:.4f},{change}")
EOF
  prev="$maps"
done
mv "$csv" "$out/convergence.csv"
rm -rf "$out/probe"
cat "$out/convergence.csv"
