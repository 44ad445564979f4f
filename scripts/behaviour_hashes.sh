#!/usr/bin/env bash
# Prints one line per check of behaviour: the trajectory hash of a random rollout of every env, and the
# hash of a short training run of every agent (its checkpoint and its logs without timings). Two builds
# that print the same lines behave the same; diff them to show a refactoring changed nothing:
#   scripts/behaviour_hashes.sh old/build/usc > old.txt; scripts/behaviour_hashes.sh build/usc > new.txt
#   diff old.txt new.txt
set -euo pipefail
USC="${1:-build/usc}"
STEPS="${USC_HASH_TRAIN_STEPS:-1500}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
envs=$("$USC" list --json | tail -1 | sed 's/},{/}\n{/g' | sed -n 's/.*"id":"\([^"]*\)".*/\1/p')
for env in $envs scenarios/examples/maze_of_boxes.yaml; do
  line=$("$USC" rollout --env "$env" --seed 3 --steps 700 --json | tail -1)
  echo "rollout $env $(echo "$line" | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')"
done
for env in CarGoal1 FetchReachSafe; do
  for agent in ddpg sc csc usc-nr usc; do
    out="$tmp/$env-$agent"
    "$USC" train --env "$env" --agent "$agent" --steps "$STEPS" --seed 1 --out "$out" \
      --set train.eval_every=500 train.log_every=250 train.checkpoint_every=750 agent.warmup_steps=300 agent.update_after=300 \
      train.progress=none > /dev/null
    # The last two columns (Time, Time/FPS) are wall clock; everything else must repeat.
    logs=$(cut -d, -f1-11 "$out/progress.csv" | sha256sum | cut -c1-16)
    model=$(sha256sum "$out/agent.bin" | cut -c1-16)
    echo "train $env $agent agent.bin=$model progress=$logs"
  done
done
