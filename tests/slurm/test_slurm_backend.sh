#!/usr/bin/env bash
# Real Slurm: starts a one-node cluster on localhost, runs a 4-run sweep through --backend slurm and
# the same sweep through the local backend, and requires the same runs and metrics from both.
# Stops the daemons it started (by PID) whatever happens.
#   test_slurm_backend.sh OMTSCAN SWEEP_YAML [SCAN_PROGRAM]
set -euo pipefail
omtscan=$1 sweep=$2 scan_program=${3:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/omtscan-slurm-test.XXXXXX)
port=$((20000 + ($$ % 20000)))
cleanup() { "$root/scripts/slurm-local-cluster" stop "$work/cluster"; rm -rf "$work"; }
trap cleanup EXIT
export $("$root/scripts/slurm-local-cluster" start "$work/cluster" "$port")
extra=()
[ -n "$scan_program" ] && extra=(--scan-program "$scan_program")
"$omtscan" experiment run "$sweep" --profile quick --out "$work/slurm" --backend slurm "${extra[@]}"
"$omtscan" experiment run "$sweep" --profile quick --out "$work/local" --jobs 2 "${extra[@]}"
# Same runs, same metrics: compare the CSVs without wall-clock columns.
strip() { /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
keep = [k for k in rows[0].keys() if "wall" not in k and "time_ms" not in k and "planning_time" not in k]
for r in sorted(rows, key=lambda r: r["key"]):
    print(",".join(r[k] for k in keep))
print(len(rows), "runs")
PY
}
a=$(strip "$work/slurm/summary.csv"); b=$(strip "$work/local/summary.csv")
echo "$a"
if [ "$a" != "$b" ]; then
  echo "slurm and local results differ:" >&2; diff <(echo "$a") <(echo "$b") >&2 || true; exit 1
fi
n=$(echo "$a" | tail -n 1 | cut -d' ' -f1)
[ "$n" -eq 4 ] || { echo "expected 4 runs, got $n" >&2; exit 1; }
grep -q ",ok," "$work/slurm/summary.csv" || { echo "no successful run" >&2; exit 1; }
ls "$work/slurm/slurm/" | grep -q task_ || { echo "no Slurm task output: did the array run?" >&2; exit 1; }
echo "slurm backend: 4 runs, same metrics as local"
