#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole chain on the emulated board: rig-sim flies its tumble and
# flight scenarios with the real firmware, the captures become sessions,
# calib fits the gyro bias (a still session), the accelerometer (six still
# faces, exported and joined) and the magnetometer (the tumble), and
# 'model --session' with those calibrations meets the accuracy goals
# against rig-sim's truth: roll and pitch RMS <= 1 deg, yaw <= 2 deg, for
# the default filter and the offline estimator.
# usage: e2e-rig-sim.sh RIG_SIM RIGSCOPE_CLI
set -u
sim=$1
cli=$2
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
db="$d/lib.db"

session() { # NAME SECONDS RIG-SIM-OPTIONS...: run, import; the truth in NAME.csv
  name=$1 secs=$2
  shift 2
  "$sim" --speed 0 --duration "$secs" --capture "$d/$name.bin" --truth "$d/$name.csv" --quiet \
    "$@" || fail "rig-sim $name"
  "$cli" import --db "$db" "$d/$name.bin" >/dev/null || fail "import $name"
}

session still 20 --scenario static
"$cli" calibrate gyro --db "$db" --session last --output "$d/gyro.json" >/dev/null ||
  fail "gyro calibration"
i=0
for face in "--roll-deg 0" "--roll-deg 180" "--roll-deg 90" "--roll-deg -90" \
  "--pitch-deg 89" "--pitch-deg -89"; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  session face$i 8 --scenario static $face
  "$cli" export --db "$db" last --csv "$d/face$i.export" >/dev/null 2>&1 || fail "export face $i"
  if [ $i -eq 1 ]; then head -1 "$d/face1.export" >"$d/faces.csv"; fi
  # one file, the faces one after another in time
  tail -n +2 "$d/face$i.export" | awk -F, -v off=$((i * 100)) 'BEGIN {OFS = ","} {$1 += off; print}' \
    >>"$d/faces.csv"
done
"$cli" calibrate accel --input "$d/faces.csv" --output "$d/accel.json" >/dev/null ||
  fail "accelerometer calibration"

session tumble 180 --scenario tumble
"$cli" calibrate mag --db "$db" --session last --output "$d/mag.json" >/dev/null ||
  fail "magnetometer calibration"
session flight 120 --scenario flight

check() { # SESSION TRUTH FILTER: within the goals
  "$cli" model --db "$db" --session "$1" --calib "$d/gyro.json" --calib "$d/accel.json" \
    --calib "$d/mag.json" --truth "$2" --truth-shift auto --declination-deg 2 --json \
    --filter "$3" \
    >"$d/report.json" 2>"$d/err" || { cat "$d/err" >&2; fail "model on session $1"; }
  awk '/"vs_truth"/ {t = 1} t && /"(roll|pitch)"/ {ax = "rp"} t && /"yaw"/ {ax = "y"}
       t && /"rms_deg"/ {v = $2 + 0; print ax, v > "/dev/stderr";
         if ((ax == "rp" && v > 1) || (ax == "y" && v > 2)) bad = 1; n++}
       END {exit !(n == 3 && !bad)}' "$d/report.json" || fail "accuracy on session $1"
}
session_of() { "$cli" sessions --db "$db" | awk -v f="$1.bin" '$0 ~ f {print $1}'; }
# the default filter, and the offline estimator (the firmware's blocks run
# backward too)
for filter in robust offline; do
  check "$(session_of tumble)" "$d/tumble.csv" $filter
  check "$(session_of flight)" "$d/flight.csv" $filter
done
exit 0
