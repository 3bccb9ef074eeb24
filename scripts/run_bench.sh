#!/usr/bin/env bash
# Runs every benchmark (ours and the peer on the same input, in one run), prints their JSON lines
# and writes them as one JSON array to the file given as $1. Expects a sourced catkin workspace.
set -eo pipefail
out=${1:?usage: run_bench.sh OUT.json}
lines=$(mktemp)
trap 'rm -f "$lines"' EXIT

libexec() {  # a package's executable in the devel (or install) space
  local dir
  dir=$(catkin_find --first-only --libexec "$1") || { echo "run_bench.sh: package $1 is not built" >&2; exit 1; }
  echo "$dir/$2"
}


here=$(cd "$(dirname "$0")/.." && pwd)
"$(libexec locale_core himm_insert_bench)" 1000000 | tee -a "$lines"
"$(libexec locale_sim sim_bench)" "$here/maps/eb_floor3.world.yaml" "$here/src/locale_sim/config/rome.yaml" |
  tee -a "$lines"
"$(libexec locale_sim vision_bench)" "$here/maps/eb_floor3.world.yaml" "$here/src/locale_sim/config/rome.yaml" |
  tee -a "$lines"
"$(libexec locale_features features_bench)" | tee -a "$lines"
/usr/bin/python3 "$here/scripts/bench_sim_node.py" | tee -a "$lines"
/usr/bin/python3 "$(libexec locale_lab lab_bench.py)" | tee -a "$lines"
# The lab's report on the real-like dataset (`make real-like`, which the Makefile's bench target runs first).
/usr/bin/python3 "$(libexec locale_lab lab_results_bench.py)" "$here/out/real_like/results.json" --prefix real_like |
  tee -a "$lines"
# Every loader fuzzed (`make fuzz`, which the Makefile's bench target runs first): one line a loader.
/usr/bin/python3 - "$here/out/fuzz/summary.json" <<'EOF' | tee -a "$lines"
import json, sys
for r in json.load(open(sys.argv[1])):
    print(json.dumps({"bench": "fuzz_" + r["loader"], "inputs": r["inputs"], "crashes": r["crashes"],
                      "hangs": r["hangs"], "seconds": r["seconds"], "ours": round(r["inputs"] / r["seconds"], 1),
                      "peer": None, "unit": "inputs/s", "ratio": None}))
EOF
# A real robot's log, where ../shared has it (else one line saying so): revisited places recognised.
revisit=$("$(libexec locale_import revisit_bench)" "${SHARED:-$here/../shared}/data/logs/mit-cscail.log" \
  --plot "$(dirname "$out")/revisit_pr.png")
echo "$revisit"
grep '^{"bench"' <<<"$revisit" >> "$lines" || true
# Needs the trained database of `make locales` (the Makefile's bench target builds it first).
"$(libexec locale_localization route_bench)" --database "$here/out/eb_floor3.locales.yaml" --routes 50 |
  tee -a "$lines"
# Recognition along routes in the floor-plan buildings takes hours (make floorplans): taken from the rows
# the repository keeps (src/locale_import/results/floorplans), made by the same code; says so.
/usr/bin/python3 - "$here/src/locale_import/results/floorplans" <<'EOF' | tee -a "$lines"
import glob, json, os, sys
rows = [json.load(open(f))["row"] for f in sorted(glob.glob(os.path.join(sys.argv[1], "*.json")))]
routed = {"%s_%s" % (r["building"], r["variant"]): r["route"] for r in rows if "route" in r}
line = {"bench": "floorplan_route_recognition", "unit": "fraction of recognitions right, lowest over the buildings",
        "source": "kept rows of make floorplans in src/locale_import/results/floorplans (%d of %d with routes)" % (
            len(routed), len(rows))}
if routed:
    ours = min(x["accuracy_with_priors"] for x in routed.values())
    peer = min(x["accuracy_without_priors"] for x in routed.values())
    line.update(ours=ours, peer=peer, ratio=ours / peer if peer else None,
                peer_name="the same recognitions without the topological priors",
                buildings={b: {"with_priors": x["accuracy_with_priors"], "without_priors": x["accuracy_without_priors"],
                               "kidnaps_recovered_within_2": x["kidnaps_recovered_within_2"] / max(1, x["kidnaps"])}
                           for b, x in routed.items()})
else:
    line.update(ours=None, peer=None, ratio=None, note="no kept row has route recognition yet: run make floorplans")
print(json.dumps(line))
EOF
# Recognition that scales: the floor-plan buildings' datasets pooled (those of a make floorplans run in
# out/floorplans); without them, the lines the repository keeps from its own run, saying so.
pooled=$(ls -d "$here"/out/floorplans/*/dataset 2>/dev/null || true)
if [ -n "$pooled" ]; then
  # shellcheck disable=SC2086
  "$(libexec locale_localization scale_bench)" $pooled --sizes 200,1000,5000 --queries 200 --candidates 10 |
    tee -a "$lines"
else
  /usr/bin/python3 - "$here/src/locale_localization/results/scale_bench.jsonl" <<'EOF' | tee -a "$lines"
import json, sys
for text in open(sys.argv[1]):
    line = json.loads(text)
    line["source"] = "kept result in src/locale_localization/results/scale_bench.jsonl (no out/floorplans datasets)"
    print(json.dumps(line))
EOF
fi
# 50 randomised deliveries in the simulated building (the whole ROS system, ~1 h at 3x real time).
DELIVERY_RUNS=${DELIVERY_RUNS:-50} "$here/scripts/run_delivery_bench.sh" | grep '^{"bench"' | tee -a "$lines"

{
  echo "["
  sed '$!s/$/,/' "$lines" | sed 's/^/  /'
  echo "]"
} > "$out.partial"
mv "$out.partial" "$out"
echo "bench: wrote $(grep -c '"bench"' "$lines") results to $out"
