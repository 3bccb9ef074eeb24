#!/bin/bash
# Randomised deliveries (launch/delivery_bench.launch) in the built workspace: one JSON line per run and a
# summary line on stdout, the full log in out/delivery_bench.log, the summary merged into out/results.json.
# DELIVERY_RUNS (default 50) and DELIVERY_SEED (default 1) choose the runs.
set -eo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
[ -f "$here/out/eb_floor3.locales.yaml" ] || { echo "run_delivery_bench.sh: no trained database; run make locales" >&2; exit 1; }
export PATH=/usr/bin:$PATH ROS_HOME=${ROS_HOME:-$here/out/ros}
roslaunch --skip-log-check "$here/launch/delivery_bench.launch" database:="$here/out/eb_floor3.locales.yaml" \
  results:="$here/out/results.json" runs:="${DELIVERY_RUNS:-50}" \
  seed:="${DELIVERY_SEED:-1}" > "$here/out/delivery_bench.log" 2>&1 || true
grep '^{"bench"' "$here/out/delivery_bench.log"
grep -q '^{"bench": "delivery",' "$here/out/delivery_bench.log" ||
  { echo "run_delivery_bench.sh: no summary; see out/delivery_bench.log" >&2; exit 1; }
