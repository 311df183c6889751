#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Old captures and libraries keep working: a capture of a rig that sends
# protocol version 1 imports and replays; the same frames in version 2
# (proto-tool transcode: every message exact) are a smaller capture that
# imports to the same session, row for row in every export; and a version
# 2 rig's own capture imports without a loss.
# usage: proto-versions.sh RIG_SIM FIRMWARE_V1 FIRMWARE CLI PROTO_TOOL
set -u
sim=$1 fw1=$2 fw2=$3 cli=$4 tool=$5
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
db="$d/lib.db"

"$sim" --firmware "$fw1" --speed 0 --duration 20 --scenario tumble --capture "$d/v1.bin" --quiet ||
  fail "rig-sim with the version 1 firmware"
"$tool" transcode "$d/v1.bin" "$d/v2.bin" 2 >"$d/tc" || { cat "$d/tc" >&2; fail "transcoding to version 2"; }
cat "$d/tc"
s1=$(wc -c <"$d/v1.bin") s2=$(wc -c <"$d/v2.bin")
[ "$s2" -lt "$s1" ] || fail "version 2 is not smaller: $s2 bytes against $s1"
"$cli" import --db "$db" "$d/v1.bin" >/dev/null || fail "import of the version 1 capture"
"$cli" import --db "$db" "$d/v2.bin" >/dev/null || fail "import of the version 2 capture"
# every export of the two sessions is the same
for kind in wide imu mag range events; do
  "$cli" export --db "$db" 1 --kind "$kind" --csv "$d/1.$kind.csv" >/dev/null 2>&1 || fail "export 1 $kind"
  "$cli" export --db "$db" 2 --kind "$kind" --csv "$d/2.$kind.csv" >/dev/null 2>&1 || fail "export 2 $kind"
  cmp -s "$d/1.$kind.csv" "$d/2.$kind.csv" || fail "the $kind exports differ"
done
rows=$(wc -l <"$d/1.wide.csv")
[ "$rows" -gt 300 ] || fail "only $rows rows exported"
# the same counts, no loss, in both
"$cli" info --db "$db" 1 | grep -E '^  (frames|samples|lost frames|integrity fails) ' >"$d/i1" &&
  "$cli" info --db "$db" 2 | grep -E '^  (frames|samples|lost frames|integrity fails) ' >"$d/i2" ||
  fail "info"
cmp -s "$d/i1" "$d/i2" || { diff "$d/i1" "$d/i2" >&2; fail "info differs"; }
grep -q '^  lost frames      0 ' "$d/i1" && grep -q '^  integrity fails  0$' "$d/i1" || fail "losses: $(cat "$d/i1")"
# the version 1 session replays
"$cli" replay --db "$db" 1 --fast --kinds imu,mag >"$d/replay" || fail "replay of the version 1 session"
[ "$(grep -c imu "$d/replay")" -gt 300 ] || fail "replay printed $(wc -l <"$d/replay") lines"
# a version 2 rig's own capture
"$sim" --firmware "$fw2" --speed 0 --duration 20 --scenario tumble --capture "$d/rig2.bin" --quiet ||
  fail "rig-sim with the version 2 firmware"
"$cli" import --db "$db" "$d/rig2.bin" >"$d/imp" || fail "import of the version 2 rig's capture"
grep -q ' 0 lost, 0 integrity failures' "$d/imp" || fail "$(cat "$d/imp")"
echo "version 1 capture $s1 bytes, the same frames in version 2 $s2 bytes: the same session"
exit 0
