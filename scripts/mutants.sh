#!/usr/bin/env bash
# Mutation check of the science code: applies each one-line mutant of scripts/mutants.txt in turn,
# rebuilds incrementally, runs the tests, and restores the file. A mutant is killed when a test fails.
# The suite of the mutated folder runs first (agents/ -> ctest -L agents, testbed/hazard/ -> hazard, ...);
# only a mutant that survives it gets the whole suite. Every mutant must be killed (docs/testing.md).
#
#   scripts/mutants.sh --dry-run     check that every find text occurs exactly once; no build
#   scripts/mutants.sh [--only 3,7]  run all mutants (or the listed ones, numbered from 1)
#
# Needs a configured build (scripts/build.sh) in $USC_BUILD_DIR (default build); jobs: $USC_JOBS (default
# nproc). The unmutated suite runs first as a baseline (skip with --no-baseline): a suite that already
# fails would "kill" every mutant. The last line is JSON: {"mutants": N, "killed": K, "survivors": [...]}
# (--dry-run: {"mutants": N, "applicable": A}). Exit 0 only when every mutant is killed (applicable).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$(pwd)"
LIST="${USC_MUTANTS:-scripts/mutants.txt}"
BUILD="${USC_BUILD_DIR:-build}"
JOBS="${USC_JOBS:-$(nproc)}"
PY="$(command -v /usr/bin/python3 || command -v python3)"
dry=0 baseline=1 only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --dry-run) dry=1 ;;
    --no-baseline) baseline=0 ;;
    --only) only="$2"; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "mutants.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

# mutate.py <list> <index> [apply|count|field N]: one small helper so that texts are taken literally.
helper="$(mktemp)"
backup="$(mktemp)"
mutated=""
restore() {
  if [ -n "$mutated" ]; then cp "$backup" "$mutated"; mutated=""; fi
}
trap 'restore; rm -f "$helper" "$backup"' EXIT
trap 'exit 130' INT TERM
cat > "$helper" <<'PYEOF'
import sys
path, index, action = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rows = []
for n, line in enumerate(open(path, encoding="utf-8"), 1):
    if not line.strip() or line.lstrip().startswith("#"):
        continue
    parts = line.rstrip("\n").split(" | ")
    if len(parts) != 4:
        sys.exit(f"{path}:{n}: expected 'file | find | replacement | what it breaks', got {len(parts)} fields")
    rows.append([n] + [p.strip() for p in parts])
if action == "size":
    print(len(rows)); sys.exit(0)
n, file, find, repl, why = rows[index - 1]
if action == "describe":
    print(f"{path}:{n} {file}: {why}"); sys.exit(0)
if action == "file":
    print(file); sys.exit(0)
try:
    text = open(file, encoding="utf-8").read()
except OSError as e:
    print(f"{path}:{n}: cannot read {file}: {e.strerror}"); sys.exit(1)
count = text.count(find)
if count != 1:
    print(f"{path}:{n}: '{find}' occurs {count} times in {file} (must be exactly once)"); sys.exit(1)
if action == "apply":
    open(file, "w", encoding="utf-8").write(text.replace(find, repl))
PYEOF
total=$("$PY" "$helper" "$LIST" 0 size)

if [ $dry -eq 1 ]; then
  ok=0
  for i in $(seq 1 "$total"); do
    if "$PY" "$helper" "$LIST" "$i" count; then ok=$((ok + 1)); fi
  done
  echo "{\"mutants\": $total, \"applicable\": $ok}"
  [ "$ok" -eq "$total" ]
  exit
fi

[ -f "$BUILD/CMakeCache.txt" ] || { echo "mutants.sh: no configured build in $BUILD (run scripts/build.sh first)" >&2; exit 2; }
# Every test program and the usc binary (the CLI suites run it); the benchmarks are left out.
all_targets="usc"
for d in tests/*/; do
  s=$(basename "$d")
  ls "$d"*.cpp > /dev/null 2>&1 && all_targets="$all_targets usc_tests_$s"
done
# The suite (ctest label) of the folder a mutated file lives in; empty = the whole suite only.
label_of() {
  case "$1" in
    agents/*) echo agents ;;
    testbed/hazard/*) echo hazard ;;
    testbed/car/*) echo car ;;
    testbed/mujoco/*) echo mujoco ;;
    testbed/*) echo testbed ;;
    metrics/*) echo metrics ;;
    *) echo "" ;;
  esac
}
build() { cmake --build "$BUILD" -j "$JOBS" --target "$@" > "$log" 2>&1; }
suite() { (cd "$BUILD" && ctest -j "$JOBS" --timeout 300 "$@" >> "$log" 2>&1); }

log="$(mktemp)"
trap 'restore; rm -f "$helper" "$backup" "$log"' EXIT
t_start=$(date +%s)
if [ $baseline -eq 1 ]; then
  echo "mutants.sh: baseline (unmutated build and whole suite)"
  build $all_targets || { cat "$log"; echo "mutants.sh: the unmutated build fails" >&2; exit 1; }
  suite || { tail -30 "$log"; echo "mutants.sh: the unmutated suite fails; fix it first" >&2; exit 1; }
  echo "mutants.sh: baseline passed in $(( $(date +%s) - t_start )) s"
fi

killed=0 ran=0
survivors=() broken=()
for i in $(seq 1 "$total"); do
  if [ -n "$only" ] && ! echo ",$only," | grep -q ",$i,"; then continue; fi
  ran=$((ran + 1))
  what=$("$PY" "$helper" "$LIST" "$i" describe)
  file=$("$PY" "$helper" "$LIST" "$i" file)
  t0=$(date +%s)
  cp "$file" "$backup"
  mutated="$file"
  if ! "$PY" "$helper" "$LIST" "$i" apply; then
    restore; broken+=("$what (not applicable)"); echo "mutant $i: NOT APPLICABLE  $what"; continue
  fi
  label=$(label_of "$file")
  verdict=survived
  if [ -n "$label" ]; then
    if ! build "usc_tests_$label"; then verdict=broken
    elif ! suite -L "^$label\$"; then verdict=killed; fi
  fi
  if [ "$verdict" = survived ]; then
    if ! build $all_targets; then verdict=broken
    elif ! suite; then verdict=killed; fi
  fi
  restore
  by=""
  # ctest's summary lines of the failed tests: "<tab>  12 - Suite.Test (Failed)" (parameters cut off).
  if [ "$verdict" = killed ]; then
    failed=$(grep -E '^[[:space:]]+[0-9]+ - .+ \(' "$log" | sed -E 's/^[[:space:]]+[0-9]+ - //; s/ \(.*//; s/[[:space:]]+#.*//' | sort -u)
    by=" by $(echo "$failed" | wc -l) tests: $(echo "$failed" | head -3 | paste -sd ' ')"
  fi
  echo "mutant $i: ${verdict^^}$by  ($(( $(date +%s) - t0 )) s)  $what"
  case "$verdict" in
    killed) killed=$((killed + 1)) ;;
    survived) survivors+=("$what") ;;
    broken) broken+=("$what (does not build)"); tail -5 "$log" ;;
  esac
done

# The build directory back in step with the unmutated sources.
build $all_targets || { cat "$log"; echo "mutants.sh: rebuilding the unmutated sources failed" >&2; }
secs=$(( $(date +%s) - t_start ))
json_list() {
  local first=1 out="["
  for s in "$@"; do
    s=${s//\\/\\\\}; s=${s//\"/\\\"}
    [ $first -eq 1 ] || out="$out, "
    out="$out\"$s\""; first=0
  done
  echo "$out]"
}
echo "mutants.sh: $ran mutants in $secs s"
if [ ${#broken[@]} -gt 0 ]; then echo "mutants.sh: broken mutants (fix scripts/mutants.txt): $(json_list "${broken[@]}")"; fi
echo "{\"mutants\": $ran, \"killed\": $killed, \"survivors\": $(json_list ${survivors[@]+"${survivors[@]}"}), \"seconds\": $secs}"
[ "$killed" -eq "$ran" ]
