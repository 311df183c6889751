#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The magnetometer-to-accelerometer alignment on the emulated rig: its
# magnetometer chip turned by a known small rotation (rig-sim
# --mag-misalign-deg), an accelerometer calibration from six still faces,
# a tumbling session calibrated with it; the rotation found, the dip spread
# before and after, and the heading error it removes (against rig-sim's
# truth, with rigscope-cli model's accelerometer + magnetometer attitude).
#   cli-align-sim.sh CLI RIG-SIM SCRATCH-DIR
set -u
cli=$1 sim=$2 d=$3
mkdir -p "$d" || exit 1
. "$(dirname "$0")/../cli-expect.sh"
mis=1.2,-0.8,1.5
rm -f "$d"/a.db* "$d"/*.bin

# six still faces (roll, pitch): level, upside down, on each side, nose up, nose down
printf 't,ax,ay,az\n' > "$d/faces.csv"
for rp in 0,0 180,0 90,0 -90,0 0,89 0,-89; do
  sim --scenario static --roll-deg "${rp%,*}" --pitch-deg "${rp#*,}" --speed 0 --duration 8 \
    --capture "$d/face.bin" --quiet && "$cli" import "$d/face.bin" --db "$d/a.db" > /dev/null &&
  "$cli" export last --db "$d/a.db" --csv "$d/face.csv" --plain-names 2> /dev/null || fail "face $rp"
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["t"] > 0.5 && $c["ax"] != "" { print $c["t"] "," $c["ax"] "," $c["ay"] "," $c["az"] }' \
    "$d/face.csv" >> "$d/faces.csv"
done
"$cli" calibrate accel --input "$d/faces.csv" --per-face 60 --json > "$d/acc.json" ||
  fail "accelerometer calibration from the six faces: exit $?"

# the rig tumbling along a path and back (a calibration turns both ways: one
# way only, the sensors' relative delay would look like a misalignment) with
# its magnetometer turned
sim --scenario tumble --turn-back-s 150 --mag-misalign-deg $mis --speed 0 --duration 302 --capture "$d/tumble.bin" \
  --truth "$d/truth.csv" --quiet && "$cli" import "$d/tumble.bin" --db "$d/a.db" > /dev/null ||
  fail "emulated tumble"
"$cli" calibrate mag --session last --db "$d/a.db" --accel-calib "$d/acc.json" --json > "$d/al.json" ||
  fail "calibrate with the alignment: exit $?"
"$cli" calibrate mag --session last --db "$d/a.db" --accel-calib "$d/acc.json" --no-align --json \
  > "$d/no.json" || fail "calibrate without the alignment: exit $?"
grep -q '"alignment_deg": null' "$d/no.json" || fail "--no-align fitted one"

# the rotation found against the one simulated: the angle of A^T R(mis)
sed -n '/"alignment": \[/,/^  \],*$/p' "$d/al.json" | tr -d '[] \n' | sed 's/"alignment"://' |
  awk -F, -v m="$mis" '{
    split(m, r, ","); pi = atan2(0, -1)
    for (k = 1; k <= 3; k++) r[k] *= pi / 180
    th = sqrt(r[1]^2 + r[2]^2 + r[3]^2); x = r[1] / th; y = r[2] / th; z = r[3] / th
    c = cos(th); s = sin(th); C = 1 - c
    R[1] = c + x*x*C;   R[2] = x*y*C - z*s; R[3] = x*z*C + y*s
    R[4] = y*x*C + z*s; R[5] = c + y*y*C;   R[6] = y*z*C - x*s
    R[7] = z*x*C - y*s; R[8] = z*y*C + x*s; R[9] = c + z*z*C
    tr = 0; for (k = 1; k <= 9; k++) tr += $k * R[k]
    e = (tr - 1) / 2; if (e > 1) e = 1
    left = atan2(sqrt(1 - e * e), e) * 180 / pi
    printf "emulated misalignment %s deg (%.2f deg): recovered to within %.3f deg\n", m, th * 180 / pi, left
    exit !(left <= 0.2) }' || fail "the rotation found is off by more than 0.2 deg"
before=$(json_num inclination_deg "$d/no.json")
after=$(json_num inclination_deg "$d/al.json")
"$cli" calibrate mag --session last --db "$d/a.db" --accel-calib "$d/acc.json" > "$d/al.txt" ||
  fail "summary: exit $?"
grep "inclination\|alignment" "$d/al.txt"
sprd_a=$(sed -n 's/.*inclination .*(spread \([0-9.]*\) deg).*/\1/p' "$d/al.txt")
sprd_b=$(sed -n 's/.*alignment .*(dip spread \([0-9.]*\) deg without it).*/\1/p' "$d/al.txt")
printf 'emulated dip spread: %s deg without the alignment, %s deg with it (inclination %.3f -> %.3f deg, 64 simulated)\n' "$sprd_b" "$sprd_a" "$before" "$after"
awk -v a="$sprd_a" -v b="$sprd_b" 'BEGIN { exit !(a < 0.3 && b > 3 * a) }' || fail "dip spread $sprd_b -> $sprd_a"

# the heading error it removes: the attitude from the accelerometer and the
# magnetometer alone, against the truth (the simulated declination is 2 deg)
for c in no al; do
  "$cli" model --session last --db "$d/a.db" --no-calib --calib "$d/acc.json" --calib "$d/$c.json" \
    --filter accmag --truth "$d/truth.csv" --truth-shift auto --declination-deg 2 --skip 3 --json \
    > "$d/model-$c.json" 2> /dev/null || fail "model with $c.json: exit $?"
done
h_no=$(truth_heading "$d/model-no.json")
h_al=$(truth_heading "$d/model-al.json")
printf 'emulated heading error (RMS against the truth while tumbling): %.2f deg without the alignment, %.2f deg with it\n' "$h_no" "$h_al"
awk -v a="$h_al" -v b="$h_no" 'BEGIN { exit !(a > 0 && b > 2 * a) }' || fail "heading error $h_no -> $h_al"
# and at rest: still poses (heading, roll, pitch), the mean heading of each
# against its truth
: > "$d/still-no.txt"; : > "$d/still-al.txt"
for pose in 0,0,0 90,0,0 180,0,0 270,0,0 45,30,-20 225,-30,20 135,20,30 315,-20,-30; do
  IFS=, read -r hd rl pt <<EOP
$pose
EOP
  sim --scenario static --heading-deg "$hd" --roll-deg "$rl" --pitch-deg "$pt" --mag-misalign-deg $mis \
    --speed 0 --duration 4 --capture "$d/still.bin" --quiet &&
    "$cli" import "$d/still.bin" --db "$d/a.db" > /dev/null &&
    "$cli" export last --db "$d/a.db" --csv "$d/still.csv" 2> /dev/null || fail "emulated still rig $pose"
  for c in no al; do
    "$cli" heading --calib "$d/$c.json" --accel-calib "$d/acc.json" --input "$d/still.csv" --declination 2 |
      awk -F, -v h="$hd" 'NR > 1 { e = $2 - h; if (e > 180) e -= 360; if (e < -180) e += 360; s += e; n++ }
        END { printf "%.4f\n", s / n }' >> "$d/still-$c.txt"
  done
done
rms() { awk '{ s += $1 * $1; n++; if ($1 > m || -$1 > m) m = ($1 < 0 ? -$1 : $1) } END { printf "%.3f deg (largest %.3f)", sqrt(s / n), m }' "$1"; }
s_no=$(rms "$d/still-no.txt") s_al=$(rms "$d/still-al.txt")
echo "emulated heading error at rest (8 poses, tilts to 36 deg): RMS $s_no without the alignment, $s_al with it"
paste "$d/still-no.txt" "$d/still-al.txt" | awk '{ a += $1 * $1; b += $2 * $2 } END { exit !(b < 0.01 * 8 && a > 16 * b) }' ||
  fail "still heading errors"
echo "alignment on the emulated rig: all checks passed"
