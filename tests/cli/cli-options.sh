#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Bad time and absurd options are refused, each with what to give instead:
# model's time going back or standing still (the line named), counts of 0
# or less, a negative thinning distance, tilt limits and declinations
# outside their circle, an empty --db, and calibrations given to model that
# were not accepted (--force) or given twice.
# usage: cli-options.sh CLI CALIB-GEN AF-TESTDATA [CLI-CAPTURE]
set -u
cli=$1 calib_gen=$2 capture=${4:-}
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
. "$(dirname "$0")/../cli-expect.sh"

"$cli" model --simulate tumble --seconds 5 --out "$d/in.csv" >/dev/null || fail "simulate"
"$calib_gen" mag >"$d/mag.csv" && "$calib_gen" gyro >"$d/gyro.csv" &&
  "$calib_gen" accel6 >"$d/accel6.csv" || fail "calib-gen"

# model: time must go forward, row after row (fit motor's rule)
awk 'NR == 2 {keep = $0; next} NR == 3 {print; print keep; next} {print}' "$d/in.csv" \
  >"$d/back.csv" # rows 2 and 3 swapped: line 3 goes back
expect 1 "line 3: time 0 s does not follow the previous row's 0.01 s (line 2)" \
  "$cli" model -i "$d/back.csv"
awk -F, -v OFS=, 'NR > 1 {$1 = 0} {print}' "$d/in.csv" >"$d/zero.csv"
expect 1 "line 3: time 0 s does not follow" "$cli" model -i "$d/zero.csv"
awk -F, 'NR != 4' "$d/in.csv" | awk -F, -v OFS=, 'NR == 4 {$1 = "0.01"} {print}' >"$d/repeat.csv"
expect 1 "without repeated times" "$cli" model -i "$d/repeat.csv" --out "$d/x.csv"
[ ! -e "$d/x.csv" ] || fail "model wrote an estimate of refused input"
"$cli" model -i "$d/in.csv" >/dev/null 2>&1 || fail "model refused time in order"

# counts, distances, angles
expect 2 "--samples takes a count of 1 or more, not 0" "$cli" calibrate gyro -i "$d/gyro.csv" --samples 0
expect 2 "not -5" "$cli" calibrate gyro -i "$d/gyro.csv" --samples -5
expect 2 "--per-face takes a count" "$cli" calibrate accel -i "$d/accel6.csv" --per-face 0
expect 2 "--min-sep takes a distance greater than 0" "$cli" calibrate mag -i "$d/mag.csv" --min-sep -1
expect 2 "--no-thin" "$cli" calibrate mag -i "$d/mag.csv" --min-sep 0
"$cli" calibrate gyro -i "$d/gyro.csv" --samples 50 >/dev/null || fail "--samples 50 refused"
"$cli" calibrate mag -i "$d/mag.csv" --unit uT --min-sep 0.5 --output "$d/mag.json" >/dev/null ||
  fail "--min-sep 0.5 refused"
expect 2 "--max-tilt takes 0 to 180 degrees, not -5" \
  "$cli" heading --calib "$d/mag.json" -i "$d/mag.csv" --max-tilt -5
expect 2 "--max-tilt takes 0 to 180" "$cli" heading --calib "$d/mag.json" -i "$d/mag.csv" --max-tilt 400
expect 2 "--declination takes the magnetic declination in degrees" \
  "$cli" heading --calib "$d/mag.json" -i "$d/mag.csv" --declination 1e300
expect 2 "-180 to 180" "$cli" heading --calib "$d/mag.json" -i "$d/mag.csv" --declination -inf
expect 2 "--declination-deg takes" "$cli" model -i "$d/in.csv" --declination-deg 1e300
expect 2 "--skip takes 0 to" "$cli" model -i "$d/in.csv" --skip -3
"$cli" heading --calib "$d/mag.json" -i "$d/mag.csv" --declination -12.5 --max-tilt 45 >/dev/null ||
  fail "heading refused sane options"

# --db '' names no file (it used to open the default library)
for c in "sessions" "info last" "replay last" "export last --csv $d/x.csv" "import $d/in.csv" \
  "record --port $d/none" "model --session last" "calibrate mag --session last"; do
  # shellcheck disable=SC2086 # the words of each command
  expect 2 "--db needs a file name" "$cli" $c --db ''
done

# model --calib: accepted ones only, unless --force; each kind once
sed 's/"accepted": true/"accepted": false/' "$d/mag.json" >"$d/unaccepted.json"
expect 1 "was not accepted when fitted" "$cli" model -i "$d/in.csv" --calib "$d/unaccepted.json"
grep -q -- "--force" "$d/err" || fail "model does not name --force"
"$cli" model -i "$d/in.csv" --calib "$d/unaccepted.json" --force >/dev/null 2>&1 || fail "--force refused"
"$cli" model -i "$d/in.csv" --calib "$d/mag.json" >/dev/null 2>&1 || fail "an accepted --calib refused"
expect 2 "given twice" "$cli" model -i "$d/in.csv" --calib "$d/mag.json" --calib "$d/mag.json"
expect 2 "both mag calibrations" "$cli" model -i "$d/in.csv" --calib "$d/mag.json" --calib "$d/unaccepted.json" --force
"$cli" calibrate gyro -i "$d/gyro.csv" --output "$d/gyro.json" >/dev/null || fail "calibrate gyro"
"$cli" model -i "$d/in.csv" --calib "$d/mag.json" --calib "$d/gyro.json" >/dev/null 2>&1 ||
  fail "one calibration of each kind refused"
# heading: the accelerometer's calibration too
"$cli" calibrate accel -i "$d/accel6.csv" --output "$d/acc.json" >/dev/null || fail "calibrate accel"
sed 's/"accepted": true/"accepted": false/' "$d/acc.json" >"$d/acc-no.json"
expect 1 "acc-no.json was not accepted" \
  "$cli" heading --calib "$d/mag.json" --accel-calib "$d/acc-no.json" -i "$d/mag.csv"
echo ok
