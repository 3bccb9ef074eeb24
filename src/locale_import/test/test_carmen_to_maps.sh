#!/bin/bash
# The command end to end: a log with a truncated line gives a map set (the line reported by number and
# skipped), a bad option or a log without scans gives exit 1 and nothing written.
set -u
exe=$1 data=$2 out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

log=$("$exe" "$data/two_scans.clf" "$out" walk1 --frame 0,0,0 2>&1) || fail "exit $? on a good log: $log"
grep -q "1 malformed lines skipped" <<<"$log" || fail "no count of skipped lines: $log"
grep -q "line 5: FLASER: 3 readings announced" <<<"$log" || fail "the truncated line is not named: $log"
grep -q "inserted 1 scans" <<<"$log" || fail "not one scan inserted: $log"
for f in walk1.yaml walk1.tiff walk1_laser.pgm walk1_laser.yaml; do [ -s "$out/$f" ] || fail "no $f"; done

log=$("$exe" "$data/two_scans.clf" "$out" walk2 --poses bogus 2>&1) && fail "a bad --poses was accepted"
grep -q "laser, odom or pos" <<<"$log" || fail "the bad option is not explained: $log"
log=$("$exe" "$data/two_scans.clf" "$out" walk3 --end 1.0 2>&1) && fail "a window without scans was accepted"
[ -e "$out/walk3.yaml" ] && fail "walk3 written without scans"
log=$("$exe" "$data/missing.clf" "$out" walk4 2>&1) && fail "a missing log was accepted"
grep -q "missing.clf" <<<"$log" || fail "the missing log is not named: $log"
echo "carmen_to_maps: all checks passed"
