#!/usr/bin/env bash
# run_fuzz.sh BIN_DIR OUT SECONDS: each loader's libFuzzer target (all, or those FUZZ_LOADERS names) for SECONDS on a corpus seeded from the
# repository's own fixtures; per loader the inputs tried, the crashes (sanitizer reports, out-of-memory)
# and hangs (an input taking over 10 s) found, and the refusals that did not name the file. Findings are
# kept under OUT/artifacts/<loader>/; OUT/summary.md and OUT/summary.json list the counts.
set -uo pipefail
BIN=$1 OUT=$2 SECONDS_EACH=$3
REPO=$(cd "$(dirname "$0")/../../.." && pwd)
SRC=$REPO/src
mkdir -p "$OUT"
# A leak at exit is not what is hunted here (yaml-cpp and MRPT keep static state); UBSan findings stop the run.
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

seeds() {
  case $1 in
    world) ls "$REPO"/maps/*.world.yaml "$SRC"/locale_world/test/data/*.yaml 2>/dev/null ;;
    robot) ls "$SRC"/locale_sim/config/*.yaml ;;
    dataset_index) ls "$SRC"/locale_fuzz/seeds/index.csv ;;
    map_manifest) ls "$SRC"/locale_core/test/data/fixture_room.yaml ;;
    map_image) ls "$SRC"/locale_core/test/data/fixture_room.tiff ;;
    database) ls "$SRC"/locale_bringup/maps/*.locales.yaml ;;
    mapper_config) ls "$SRC"/locale_mapping/config/*.yaml "$REPO"/test/config/*.yaml ;;
    carmen) ls "$SRC"/locale_import/test/data/*.clf ;;
    trajectory) ls "$SRC"/locale_fuzz/seeds/trajectory.txt ;;
    rawlog) ls "$SRC"/locale_import/test/data/*.rawlog ;;
  esac
}

LOADERS=${FUZZ_LOADERS:-"world robot dataset_index map_manifest map_image database mapper_config carmen trajectory rawlog"}
echo "| loader | inputs tried | crashes | hangs | refusals not naming the file | seconds |" > "$OUT/summary.md"
echo "| --- | --- | --- | --- | --- | --- |" >> "$OUT/summary.md"
json="["
for loader in $LOADERS; do
  corpus=$OUT/corpus/$loader artifacts=$OUT/artifacts/$loader
  mkdir -p "$corpus" "$artifacts"
  for s in $(seeds $loader); do
    cp "$s" "$corpus/seed_$(basename "$s")"
    # A gzip-compressed rawlog: its plain bytes too, so that mutations reach the records, not the CRC.
    if [ "$loader" = rawlog ] && gzip -t "$s" 2>/dev/null; then gzip -dc "$s" > "$corpus/seed_plain_$(basename "$s")"; fi
  done
  log=$OUT/$loader.log refusals=$OUT/$loader.unnamed_refusals
  rm -f "$refusals"
  # Fork mode goes on past a crash, a hang or an out-of-memory input and keeps each as an artifact.
  LOCALE_FUZZ_REFUSALS=$refusals "$BIN/fuzz_$loader" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -timeout=10 \
    -rss_limit_mb=2048 -max_len=262144 -max_total_time="$SECONDS_EACH" -artifact_prefix="$artifacts/" \
    "$corpus" > "$log" 2>&1
  tried=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')
  crashes=$(find "$artifacts" -name 'crash-*' -o -name 'oom-*' | wc -l)
  hangs=$(find "$artifacts" -name 'timeout-*' | wc -l)
  unnamed=0; [ ! -f "$refusals" ] || unnamed=$(awk '{s += $1} END {print s + 0}' "$refusals")
  echo "| $loader | ${tried:-0} | $crashes | $hangs | $unnamed | $SECONDS_EACH |" >> "$OUT/summary.md"
  json+="{\"loader\": \"$loader\", \"inputs\": ${tried:-0}, \"crashes\": $crashes, \"hangs\": $hangs, \"unnamed_refusals\": $unnamed, \"seconds\": $SECONDS_EACH},"
  echo "fuzz: $loader: ${tried:-0} inputs, $crashes crashes, $hangs hangs, $unnamed refusals not naming the file ($log)"
  [ "$unnamed" = 0 ] || echo "      the first: $(head -1 "$refusals" | cut -d' ' -f2-)"
done
echo "${json%,}]" > "$OUT/summary.json"
cat "$OUT/summary.md"
