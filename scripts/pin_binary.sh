#!/usr/bin/env bash
# Pins one commit's `usc` for sweeps that outlive a sitting: its binary (Release, built from a clean export
# of that commit), its configs/ and models/, and order.sh, which runs given items of a sweep one at a time:
#   scripts/pin_binary.sh COMMIT [DIR]          # DIR defaults to /work/pinned/<short commit>
#   DIR/order.sh SWEEP_DIR I J ...              # usc sweep run SWEEP_DIR --index I, then J, ...
# A sweep planned and run with DIR/usc never sees later code: re-planning with it gives the same ids, so a
# machine lost mid-sweep is replaced by pinning the same commit again (docs/experiments.md).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: scripts/pin_binary.sh COMMIT [DIR]"; exit 2; }
C="$(git rev-parse --short "$1^{commit}")"
DIR="${2:-/work/pinned/$C}"
[ -e "$DIR/usc" ] && { echo "pin_binary.sh: $DIR/usc exists; remove it or give another DIR"; exit 1; }
SRC="$(mktemp -d)"
trap 'rm -rf "$SRC"' EXIT
git archive "$C" | tar -x -C "$SRC"
cmake -S "$SRC" -B "$SRC/build" -DCMAKE_BUILD_TYPE=Release -DUSC_PYTHON=OFF -DUSC_BUILD_TESTS=OFF -DUSC_BUILD_BENCH=OFF > "$SRC/configure.log" 2>&1 || {
  cat "$SRC/configure.log"; echo "pin_binary.sh: configure failed"; exit 1; }
cmake --build "$SRC/build" --target usc -j "${USC_JOBS:-$(nproc)}"
mkdir -p "$DIR"
cp "$SRC/build/usc" "$DIR/usc.tmp" && mv "$DIR/usc.tmp" "$DIR/usc"
git archive "$C" configs models | tar -x -C "$DIR"
cat > "$DIR/order.sh" <<'ORDER'
#!/usr/bin/env bash
# Runs the given items of a sweep one after another on this pinned binary: order.sh DIR I J ...
P="$(cd "$(dirname "$0")" && pwd)"; DIR="$1"; shift
cd "$P"
for i in "$@"; do echo "$(date -Is) item $i"; USC_MODEL_DIR="$P/models" ./usc sweep run "$DIR" --index "$i"; done
ORDER
chmod +x "$DIR/order.sh"
echo "$C" > "$DIR/COMMIT"
echo "pinned $C in $DIR"
