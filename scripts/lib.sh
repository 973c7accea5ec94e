# Shared helpers of the scripts/ entry points. Sourced, not run.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
JOBS=${JOBS:-2}
# Optional: serialise builds on a shared machine (OMTSCAN_BUILD_LOCK=/tmp/omtscan-build.lock).
LOCK=()
if [ -n "${OMTSCAN_BUILD_LOCK:-}" ] && command -v flock >/dev/null; then LOCK=(flock "$OMTSCAN_BUILD_LOCK"); fi

say() { printf '==> %s\n' "$*"; }

# configure PRESET [extra cmake args...]: configures once; later calls are no-ops unless the
# preset's cache is missing.
configure() {
  local preset=$1; shift
  local dir="$ROOT/build/$preset"
  if [ ! -f "$dir/build.ninja" ]; then
    say "configuring $preset"
    cmake --preset "$preset" -S "$ROOT" "$@" >"$ROOT/build/configure-$preset.log" 2>&1 ||
      { cat "$ROOT/build/configure-$preset.log" >&2; echo "configure of $preset failed" >&2; exit 1; }
  fi
}

# build PRESET [targets...]
build() {
  local preset=$1; shift
  local dir="$ROOT/build/$preset"
  local t=()
  for x in "$@"; do t+=(--target "$x"); done
  say "building $preset ${*:-(all)}"
  "${LOCK[@]}" cmake --build "$dir" -j"$JOBS" "${t[@]}"
}

mkdir -p "$ROOT/build"
