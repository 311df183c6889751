#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope-cli calibrate and heading, end to end:
#   cli-calib.sh CLI CALIB-GEN SCRATCH-DIR SHARED-DATA-DIR [FAKE-RIG [RIG-SIM]]
# Generated data always; a recorded session when the core's fake rig is
# built; emulated sessions when the firmware and rig-sim are built; the real
# MPU6050 + HMC5883L recording when the shared directory is there.
set -u
cli=$1 gen=$2 dir=$3 shared=${4:-} fake=${5:-} sim=${6:-}
mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $*" >&2; exit 1; }
json_num() { sed -n "s/^ *\"$1\": \([-0-9.e+]*\),*$/\1/p" "$2"; }
# meson passes fake-rig and rig-sim only when it builds them: one it names
# and that is not there fails
for part in $fake $sim; do
  [ -x "$part" ] || fail "$part is not there, though meson built it for this test"
done

"$gen" mag > "$dir/mag.csv" && "$gen" ring > "$dir/ring.csv" && "$gen" poses > "$dir/poses.csv" &&
"$gen" accel6 > "$dir/accel6.csv" && "$gen" gyro > "$dir/gyro.csv" &&
"$gen" poses-acc > "$dir/poses-acc.csv" || fail "calib-gen"

# a good magnetometer calibration: accepted, exit 0, the documented JSON fields
"$cli" calibrate mag --input "$dir/mag.csv" --unit uT --json > "$dir/mag.json" || fail "calibrate mag exit $?"
for k in offset matrix field_strength residual_rms_pct coverage_pct accepted reasons; do
  grep -q "\"$k\":" "$dir/mag.json" || fail "no $k in the JSON"
done
grep -q '"accepted": true' "$dir/mag.json" || fail "not accepted"
res=$(json_num residual_rms_pct "$dir/mag.json")
awk -v r="$res" 'BEGIN { exit !(r > 0 && r < 1) }' || fail "residual $res"
inc=$(json_num inclination_deg "$dir/mag.json")
awk -v i="$inc" 'BEGIN { exit !(i > 59 && i < 61) }' || fail "inclination $inc (60 simulated)"
"$cli" calibrate mag --input "$dir/mag.csv" --unit uT > "$dir/mag.txt" || fail "summary exit $?"
grep -q "accepted  *yes" "$dir/mag.txt" || fail "summary does not say accepted"

# headings of static poses (true_deg is ignored by the CLI, checked here)
"$cli" heading --calib "$dir/mag.json" --input "$dir/poses.csv" --declination 0 > "$dir/poses.out" || fail "heading exit $?"
rows_in=$(($(wc -l < "$dir/poses.csv") - 1)); rows_out=$(($(wc -l < "$dir/poses.out") - 1))
[ "$rows_in" -eq "$rows_out" ] || fail "heading printed $rows_out rows for $rows_in"
head -1 "$dir/poses.out" | grep -q '^t,heading_deg,' || fail "heading header: $(head -1 "$dir/poses.out")"
paste -d, "$dir/poses.csv" "$dir/poses.out" | awk -F, 'NR > 1 {
    e = $13 - $11; if (e > 180) e -= 360; if (e < -180) e += 360; s += e * e; n++
    if (e > m || -e > m) m = (e < 0 ? -e : e) }
  END { printf "heading on %d static poses: RMS %.3f deg, max %.3f deg\n", n, sqrt(s / n), m;
        exit !(sqrt(s / n) < 0.3 && m < 1) }' || fail "heading error"
# declination shifts the true heading
"$cli" heading --calib "$dir/mag.json" --input "$dir/poses.csv" --declination 3.5 |
  awk -F, 'NR == 2 { d = $2 - $3; if (d < 0) d += 360; exit !(d > 3.49 && d < 3.51) }' || fail "declination"

# rejected with reasons: one plane; exit 1; the JSON still printed
"$cli" calibrate mag --input "$dir/ring.csv" --unit uT --json > "$dir/ring.json" 2> "$dir/ring.err"
[ $? -eq 1 ] || fail "a ring was not rejected with exit 1"
grep -q '"accepted": false' "$dir/ring.json" || fail "ring accepted"
grep -q "turn it about the other axes" "$dir/ring.err" || fail "no reason for the ring: $(cat "$dir/ring.err")"
"$cli" heading --calib "$dir/ring.json" --input "$dir/poses.csv" > /dev/null 2>&1
[ $? -eq 1 ] || fail "heading used a rejected calibration"
# the field gate: µT data stated as gauss is 100 times too strong
"$cli" calibrate mag --input "$dir/mag.csv" --unit gauss 2> "$dir/gauss.err" > /dev/null
[ $? -eq 1 ] && grep -q "too strong for the Earth's" "$dir/gauss.err" || fail "field gate"

# accelerometer six faces, gyro at rest
"$cli" calibrate accel --input "$dir/accel6.csv" --json > "$dir/acc.json" || fail "calibrate accel exit $?"
grep -q '"kind": "accel"' "$dir/acc.json" && grep -q '"accepted": true' "$dir/acc.json" || fail "accel JSON"
"$cli" calibrate gyro --input "$dir/gyro.csv" --json > "$dir/gyro.json" || fail "calibrate gyro exit $?"
# the accelerometer's calibration fixes the tilt the heading depends on
heading_rms() {
  paste -d, "$1" "$2" | awk -F, 'NR > 1 { e = $13 - $11; if (e > 180) e -= 360; if (e < -180) e += 360
    s += e * e; n++ } END { printf "%.4f", sqrt(s / n) }'
}
"$cli" heading --calib "$dir/mag.json" --input "$dir/poses-acc.csv" > "$dir/pa-raw.out" || fail "heading, raw accel"
"$cli" heading --calib "$dir/mag.json" --accel-calib "$dir/acc.json" --input "$dir/poses-acc.csv" \
  > "$dir/pa-cal.out" || fail "heading --accel-calib: exit $?"
raw=$(heading_rms "$dir/poses-acc.csv" "$dir/pa-raw.out"); cal=$(heading_rms "$dir/poses-acc.csv" "$dir/pa-cal.out")
echo "heading with a biased accelerometer: RMS $raw deg, with its six-face calibration $cal deg"
awk -v r="$raw" -v c="$cal" 'BEGIN { exit !(c < 0.3 && r > 3 * c) }' || fail "accel calibration in heading"
"$cli" heading --calib "$dir/mag.json" --accel-calib "$dir/mag.json" --input "$dir/poses.csv" 2> "$dir/kind.err" > /dev/null
[ $? -eq 1 ] && grep -q "of kind mag where one of kind accel is needed" "$dir/kind.err" || fail "accel-calib of the wrong kind: $(cat "$dir/kind.err")"
off=$(sed -n '/"offset"/s/.*\[\([^,]*\),.*/\1/p' "$dir/gyro.json")
awk -v o="$off" 'BEGIN { exit !(o > 0.020 && o < 0.022) }' || fail "gyro offset $off (0.021 simulated)"

# bad input: exit 1 with the line; bad options: exit 2
printf 'mx,my,mz\n1,2,3\n4,nan,6\n' > "$dir/bad.csv"
"$cli" calibrate mag --input "$dir/bad.csv" 2> "$dir/bad.err"
[ $? -eq 1 ] && grep -q "line 3, column 'my'" "$dir/bad.err" || fail "bad CSV: $(cat "$dir/bad.err")"
"$cli" calibrate mag --input "$dir/mag.csv" --axes x,x,z 2> /dev/null; [ $? -eq 2 ] || fail "bad --axes"
"$cli" calibrate mag --input "$dir/mag.csv" --method circle 2> /dev/null; [ $? -eq 2 ] || fail "bad --method"
"$cli" calibrate compass --input "$dir/mag.csv" 2> /dev/null; [ $? -eq 2 ] || fail "bad kind"
"$cli" heading --input "$dir/poses.csv" 2> /dev/null; [ $? -eq 2 ] || fail "heading without --calib"

# a recorded session (the fake rig turns about the vertical only)
if [ -n "$fake" ]; then
  rm -f "$dir/s.db" "$dir/s.db-wal" "$dir/s.db-shm"
  "$fake" --link "$dir/pty" --speed 10 --duration 60 --wait-open > /dev/null 2>&1 &
  fpid=$!
  for _ in $(seq 300); do [ -e "$dir/pty" ] && break; sleep 0.2; done # polled, 60 s at most
  [ -e "$dir/pty" ] || fail "fake-rig made no link in 60 s"
  # 4 s: on a busy machine the fake rig turns less in 2 s than the 100 readings the
  # fit needs before it can say what is missing
  "$cli" record --port "$dir/pty" --db "$dir/s.db" --duration 4 -q > /dev/null 2>&1
  rec=$?
  kill "$fpid" 2> /dev/null; wait "$fpid" 2> /dev/null
  [ $rec -eq 0 ] || fail "record for the session test: exit $rec"
  "$cli" calibrate mag --session last --db "$dir/s.db" > "$dir/sess.txt" 2> "$dir/sess.err"
  [ $? -eq 1 ] && grep -q "turn it about the other axes" "$dir/sess.err" || fail "session mag: $(cat "$dir/sess.err")"
  grep -q "from session 1" "$dir/sess.txt" || fail "session mag summary"
  "$cli" calibrate gyro --session last --db "$dir/s.db" --save > "$dir/gsess.txt" || fail "session gyro: exit $?"
  grep -q "saved as  *calibration 1" "$dir/gsess.txt" || fail "session gyro not saved: $(cat "$dir/gsess.txt")"
  "$cli" calibrate mag --session 7 --db "$dir/s.db" 2> /dev/null; [ $? -eq 1 ] || fail "missing session"
  echo "recorded session: read, judged and saved"
fi

# emulated sessions: the rig tumbling (hard iron 12,-7,4 uT in body axes by
# default), then still at a known attitude
if [ -n "$fake" ] && [ -n "$sim" ]; then
  # libsimavr's ELF loader leaks by design; that is not what this tests
  sim() { ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" "$sim" "$@"; }
  rm -f "$dir/e.db" "$dir/e.db-wal" "$dir/e.db-shm"
  sim --scenario tumble --speed 0 --duration 200 --capture "$dir/tumble.bin" --quiet &&
  "$cli" import "$dir/tumble.bin" --db "$dir/e.db" > /dev/null || fail "emulated tumble session"
  "$cli" calibrate mag --session last --db "$dir/e.db" --json > "$dir/emu.json" || fail "emulated calibration: exit $?"
  sed -n '/"offset"/s/.*\[\(.*\)\].*/\1/p' "$dir/emu.json" | awk -F, '{
      d = ($1 - 12) ^ 2 + ($2 + 7) ^ 2 + ($3 - 4) ^ 2
      printf "emulated tumble: offset %.3f %.3f %.3f uT (hard iron 12 -7 4)\n", $1, $2, $3
      exit !(d < 0.05) }' || fail "emulated hard iron"
  sim --scenario static --heading-deg 123 --roll-deg 20 --pitch-deg -15 --speed 0 --duration 10 \
    --capture "$dir/static.bin" --quiet && "$cli" import "$dir/static.bin" --db "$dir/e.db" > /dev/null &&
  "$cli" export last --db "$dir/e.db" --csv "$dir/static.csv" 2> /dev/null || fail "emulated static session"
  # the simulated declination is 2 deg; the accelerometer's uncalibrated bias
  # tilts roll and pitch by under 2 deg, which moves the heading a little
  "$cli" heading --calib "$dir/emu.json" --input "$dir/static.csv" --declination 2 |
    awk -F, 'NR > 1 { s += $2; n++ } END { printf "emulated still rig at 123 deg: heading %.2f deg\n", s / n
      exit !(n > 50 && s / n > 121.5 && s / n < 124.5) }' || fail "emulated heading"
fi

# the real recording
real="$shared/hmc5883l_mpu6050"
if [ -z "$shared" ] || [ ! -f "$real/full-sphere_hmc5883l.csv" ]; then
  echo "generated data passed; the real recording is absent ($real): skipped that part"
  exit 0
fi
cols=mx=mag_x_gauss,my=mag_y_gauss,mz=mag_z_gauss,t=t_s
"$cli" calibrate mag --input "$real/full-sphere_hmc5883l.csv" --columns $cols --axes x,-y,-z \
  --unit gauss --json > "$dir/real.json" || fail "calibrate on the recording: exit $?"
grep -q '"accepted": true' "$dir/real.json" || fail "recording not accepted"
res=$(json_num residual_rms_pct "$dir/real.json")
echo "real full-sphere recording: ellipsoid residual $res % of the field"
awk -v r="$res" 'BEGIN { exit !(r <= 0.6) }' || fail "residual $res % > 0.6 %"
"$cli" heading --calib "$dir/real.json" --columns $cols \
  --input "$real/rotate-ccw-around-z-pointing-up_hmc5883l.csv" 2> /dev/null |
  awk -F, 'NR > 2 { d = $2 - p; if (d > 180) d -= 360; if (d < -180) d += 360; s += d }
    NR > 1 { p = $2 }
    END { printf "two counter-clockwise turns: heading changed by %.1f deg\n", s; exit !(s < -680 && s > -760) }' ||
  fail "heading while turning"
echo "cli calibrate/heading: all checks passed"
