#!/bin/bash
# log_to_maps end to end on a CARMEN log: a log with a truncated line gives a map set (the line reported by number and
# skipped), a bad option or a log without scans gives exit 1 and nothing written; rawlogs, datasets of visits, aligned
# locales, a corrected trajectory.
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
log=$("$exe" "$data/two_scans.clf" "$out" walk5 --format mrpt 2>&1) && fail "a bad --format was accepted"
grep -q "carmen or rawlog" <<<"$log" || fail "the bad format is not explained: $log"
# An MRPT rawlog (observations only: odometry and a 181-beam scan, three times), whole and cut short.
log=$("$exe" "$data/three_scans.rawlog" "$out" drive1 2>&1) || fail "exit $? on a good rawlog: $log"
grep -q "6 records: 3 laser scans" <<<"$log" || fail "not 3 scans read: $log"
[ -s "$out/drive1_laser.yaml" ] || fail "no drive1_laser.yaml"
head -c 2000 "$data/three_scans.rawlog" > "$out/cut.rawlog"
log=$("$exe" "$out/cut.rawlog" "$out" drive2 2>&1) || fail "exit $? on a cut rawlog: $log"
grep -q "record 4: Exception while parsing" <<<"$log" || fail "the cut record is not named: $log"
grep -q "3 records: 1 laser scans" <<<"$log" || fail "the records before the cut are not kept: $log"
# A dataset from a drive: 10 s in the corridor, 30 s in room A, 10 s back in the corridor, one scan a
# second; the room is visited once (its door region only in passing, under --min-visit).
cat > "$out/locales.yaml" <<'YAML'
locales:
  - {id: room_a, name: Room A, type: room, frame: [0, 2, 1.5707963], polygon: [[-2, 2], [2, 2], [2, 6], [-2, 6]]}
  - {id: door_a, type: door, frame: [0, 2, 1.5707963], polygon: [[-1, 0], [1, 0], [1, 2], [-1, 2]]}
YAML
awk 'BEGIN { for (t = 0; t < 50; ++t) { y = (t < 10 || t >= 40) ? -1 : 3 + 0.02 * (t - 10);
  printf "ODOM 0 %.3f 1.5707963 0 0 0 %d host %d\n", y, t, t;
  printf "FLASER 181"; for (i = 0; i < 181; ++i) printf " 2.0"; printf " 0 %.3f 1.5707963 0 %.3f 1.5707963 %d host %d\n", y, y, t, t } }' \
  > "$out/drive.clf"
log=$("$exe" "$out/drive.clf" "$out/dataset" --locales "$out/locales.yaml" 2>&1) || fail "exit $? on a dataset: $log"
grep -q "1 visits of 20 s or more to 2 locales" <<<"$log" || fail "not one visit: $log"
[ "$(wc -l < "$out/dataset/index.csv")" = 2 ] || fail "index.csv: $(cat "$out/dataset/index.csv")"
grep -q "^room_a,Room A,room,1,,0.580,29.000,,,,room_a/room_a_visit1," "$out/dataset/index.csv" ||
  fail "the visit's row: $(cat "$out/dataset/index.csv")"
[ -s "$out/dataset/room_a/room_a_visit1.yaml" ] || fail "no room_a_visit1 map set"
# The same locales given in a frame whose origin lies 10 m east (exact in floating point: the maps must
# be the same bytes; turned frames: locale_import_tests): --align puts them back.
cat > "$out/turned.yaml" <<'YAML'
locales:
  - {id: room_a, name: Room A, type: room, frame: [-10, 2, 1.5707963], polygon: [[-12, 2], [-8, 2], [-8, 6], [-12, 6]]}
YAML
log=$("$exe" "$out/drive.clf" "$out/dataset6" --locales "$out/turned.yaml" --align 10,0,0 2>&1) ||
  fail "exit $? with --align: $log"
grep -q "1 visits of 20 s or more to 1 locales" <<<"$log" || fail "--align: not one visit: $log"
cmp -s "$out/dataset/room_a/room_a_visit1_laser.pgm" "$out/dataset6/room_a/room_a_visit1_laser.pgm" ||
  fail "--align: not the same map as the locales given in the log's frame"
log=$("$exe" "$out/drive.clf" "$out/dataset2" --locales "$out/locales.yaml" --min-visit 60 2>&1) &&
  fail "a dataset without visits was accepted"
[ -e "$out/dataset2/index.csv" ] && fail "an index without visits was written"
log=$("$exe" "$out/drive.clf" "$out/dataset3" walk --locales "$out/locales.yaml" 2>&1) && fail "NAME and --locales"
log=$("$exe" "$out/drive.clf" "$out/dataset4" --plan plan.png 2>&1) && fail "--plan without --labels"
grep -q "go together" <<<"$log" || fail "--plan alone is not explained: $log"
log=$("$exe" "$out/drive.clf" "$out/dataset5" --world "$out/missing.world.yaml" 2>&1) && fail "a missing world"
grep -q "missing.world.yaml" <<<"$log" || fail "the missing world is not named: $log"
# A SLAM trajectory in place of odometry that never moved (the robot's and the laser's poses stuck in the
# corridor): the same visit and the same map as the drive's own poses.
awk 'BEGIN { for (t = 0; t < 50; ++t) { y = (t < 10 || t >= 40) ? -1 : 3 + 0.02 * (t - 10);
  printf "ODOM 0 -1 1.5707963 0 0 0 %d host %d\n", t, t;
  printf "FLASER 181"; for (i = 0; i < 181; ++i) printf " 2.0"; printf " 0 -1 1.5707963 0 -1 1.5707963 %d host %d\n", t, t;
  printf "%d 0 %.3f 1.5707963\n", t, y > "/dev/stderr" } }' > "$out/stuck.clf" 2> "$out/trajectory.txt"
log=$("$exe" "$out/stuck.clf" "$out/dataset7" --locales "$out/locales.yaml" --trajectory "$out/trajectory.txt" 2>&1) ||
  fail "exit $? with --trajectory: $log"
grep -q "50 poses; 0 malformed lines skipped" <<<"$log" || fail "--trajectory: the file's poses: $log"
grep -q "1 visits of 20 s or more to 2 locales" <<<"$log" || fail "--trajectory: not one visit: $log"
cmp -s "$out/dataset/room_a/room_a_visit1_laser.pgm" "$out/dataset7/room_a/room_a_visit1_laser.pgm" ||
  fail "--trajectory: not the same map as the drive's own poses"
log=$("$exe" "$out/stuck.clf" "$out" walk6 --trajectory "$out/trajectory.txt" --poses odom 2>&1) &&
  fail "--trajectory with --poses was accepted"
grep -q "leave out --poses" <<<"$log" || fail "--trajectory with --poses is not explained: $log"
log=$("$exe" "$out/stuck.clf" "$out" walk7 --trajectory "$out/missing.txt" 2>&1) && fail "a missing trajectory"
grep -q "missing.txt" <<<"$log" || fail "the missing trajectory is not named: $log"
echo "log_to_maps: all checks passed"
