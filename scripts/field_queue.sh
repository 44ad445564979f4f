#!/usr/bin/env bash
# The field-protocol sweeps of issue 31 (calibration, Table 1, Table 2) as two lanes, one per core, on a pinned
# binary (scripts/pin_binary.sh). Plans every grid (finished items keep their results: same ids), then runs one
# lane's items one at a time in its priority order; finished items are skipped, interrupted ones resume from their
# checkpoints. Start both lanes on a 2-core machine:
#   scripts/field_queue.sh /work/pinned/eb0a194 /work/sweeps a &
#   scripts/field_queue.sh /work/pinned/eb0a194 /work/sweeps b &
# Lane `short`, for a sitting's last hours on a core whose lane would start a 3M-step item that cannot finish before
# the machine may go: the 1M-step car items (CarGoal2, then CarButton1 and CarButton2) in their lanes' order. It can
# run beside the lane that owns them: an item the other lane is running is busy (usc sweep run's item lock) and
# skipped, so the two leapfrog and whole seeds still land first.
# --dry-run as a fourth argument prints the lane's items ("FOLDER INDEX" per line) and plans or runs nothing
# (python/tests/test_field_queue_script.py checks that the two lanes cover every item once).
# Folders: field_hc (HalfCheetahVelocity: calibration = Table 1 items 0-9), field_cg1 (CarGoal1, likewise),
# field_t1_cg2 (CarGoal2 with cost maps), field_t1_rest (CarButton1, CarButton2, FetchReachSafe), field_width (item 1's
# 256x256 check on CarGoal1: ddpg and sc, seeds 20-21, about 4 h of a core each, resumed over sittings). Rows of
# folders lost with a machine: usc sweep collect DIR --keep docs/results/<committed>.csv.
# An item with a row in a committed rows file (docs/results/field_*.csv of this checkout, or of the folder
# USC_KEPT_ROWS names; scripts/committed_row.py) is skipped, so a re-planned folder on a new machine runs only what
# has not landed. On field_cg1 a row counts only with its cost maps, which is why its calibration items run again.
set -euo pipefail
[ $# -eq 3 ] || { [ $# -eq 4 ] && [ "$4" = --dry-run ]; } || {
  echo "usage: scripts/field_queue.sh PIN_DIR SWEEPS_DIR a|b|short [--dry-run]"; exit 2; }
S="$2"; LANE="$3"; DRY="${4:-}"
case "$LANE" in a|b|short) ;; *) echo "field_queue.sh: lane is a, b or short"; exit 2 ;; esac
if [ -z "$DRY" ]; then
  P="$(cd "$1" && pwd)"
  export USC_MODEL_DIR="$P/models"
  mkdir -p "$S"
fi
plan() { [ -n "$DRY" ] || (cd "$P" && ./usc sweep plan "configs/grids/$1.yaml" --out "$S/$2" > /dev/null); }
# Two lanes plan the same grids at once: the planner's atomic write makes that safe, and the plans are equal.
plan field_table1_halfcheetah field_hc
plan field_table1_cargoal1 field_cg1
plan field_table1_cargoal2 field_t1_cg2
plan field_table1_rest field_t1_rest
plan field_width_check field_width
# Item index of row R (0 ddpg, 1 sc, 2 csc, 3 usc-nr, 4 usc, 5 usc-cons), seed position K, env E of a grid
# with NS seeds: (E * 6 + R) * NS + K. The lists interleave seeds so that whole seeds land first.
seq_rows() {   # seq_rows ENV NSEEDS ROW... : every seed of the given rows, seed-major
  local e=$1 ns=$2; shift 2
  for k in $(seq 0 $((ns - 1))); do for r in "$@"; do echo -n "$(((e * 6 + r) * ns + k)) "; done; done
}
KEPT="${USC_KEPT_ROWS:-$(cd "$(dirname "$0")/.." && pwd)/docs/results}"
COMMITTED="$(cd "$(dirname "$0")" && pwd)/committed_row.py"
run() {   # run FOLDER INDEX...: field_cg1's rows count as landed only with their cost maps (Table 2's CarGoal1)
  local dir=$1 maps=""; shift
  [ "$dir" = field_cg1 ] && maps=--maps
  for i in "$@"; do
    if [ -n "$DRY" ]; then echo "$dir $i"
    elif python3 "$COMMITTED" "$S/$dir/manifest.json" "$i" "$KEPT" $maps; then
      echo "$(date -Is) $dir item $i: its row is committed in $KEPT, skipped"
    else "$P/order.sh" "$S/$dir" "$i"; fi
  done
}
case "$LANE" in
  a)
    run field_hc 0 1 2 3 4    # calibration: DDPG on HalfCheetahVelocity, seeds 20-24
    run field_t1_cg2 $(seq_rows 0 5 0 1 2 3 4 5)    # Table 1 and Table 2 on CarGoal2
    run field_width 0 2       # the 256x256 check, seed 20: ddpg, sc
    run field_hc $(seq_rows 0 5 2 3 4 5 | cut -d' ' -f1-10)
    run field_t1_rest $(seq_rows 2 3 0 1 2 3 4 5)   # FetchReachSafe
    ;;
  b)
    run field_hc 5 6 7 8 9    # calibration: SC on HalfCheetahVelocity, seeds 20-24
    run field_cg1 $(seq_rows 0 5 2 3 4 5)           # Table 1 on CarGoal1: the rows beyond the calibration's
    run field_cg1 5 0 6 1 7 2 3 8 4 9               # the calibration items again, for their cost maps
    run field_width 1 3       # the 256x256 check, seed 21: ddpg, sc
    run field_t1_rest $(seq_rows 0 3 0 1 2 3 4 5) $(seq_rows 1 3 0 1 2 3 4 5)   # CarButton1, CarButton2
    run field_hc $(seq_rows 0 5 2 3 4 5 | cut -d' ' -f11-20)
    ;;
  short)
    run field_t1_cg2 $(seq_rows 0 5 0 1 2 3 4 5)
    run field_t1_rest $(seq_rows 0 3 0 1 2 3 4 5) $(seq_rows 1 3 0 1 2 3 4 5)
    ;;
esac
