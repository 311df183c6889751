#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope-cli model end to end: synthetic data with truth, the estimate
# CSV, the JSON report against the truth, the airframe file, and bad input
# with its exit status and line number.
# usage: cli-model.sh RIGSCOPE_CLI
set -u
cli=$1
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
. "$(dirname "$0")/../cli-expect.sh"

# 40 s of the flight manoeuvre with its truth
"$cli" model --simulate flight --seconds 40 --out "$d/in.csv" --truth-out "$d/truth.csv" \
  >/dev/null || fail "simulate flight"
head -1 "$d/in.csv" | grep -q '^t,gx,gy,gz,ax,ay,az,mx,my,mz$' || fail "input header"
rows=$(($(wc -l <"$d/in.csv") - 1))
[ "$rows" -eq 4001 ] || fail "expected 4001 sample sets, got $rows"

# the estimate: one row per sample set, the documented header
"$cli" model --input "$d/in.csv" --out "$d/est.csv" --truth "$d/truth.csv" --skip 10 --json \
  >"$d/report.json" || fail "model on the simulated flight"
head -1 "$d/est.csv" | grep -q '^t,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg$' || fail "output header"
[ $(($(wc -l <"$d/est.csv") - 1)) -eq "$rows" ] || fail "output rows"
grep -q '"filter": "robust"' "$d/report.json" || fail "no robust entry"
grep -q '"vs_truth"' "$d/report.json" || fail "no truth comparison"
# every RMS against the truth within the goals (roll, pitch <= 1, yaw <= 2 deg)
awk '/"vs_truth"/ {t = 1} t && /"(roll|pitch)"/ {ax = "rp"} t && /"yaw"/ {ax = "y"}
     t && /"rms_deg"/ {v = $2 + 0; if ((ax == "rp" && v > 1) || (ax == "y" && v > 2)) bad = 1; n++}
     END {exit !(n == 3 && !bad)}' "$d/report.json" || fail "flight accuracy against truth"

# every filter; the CSV on standard output
"$cli" model -i "$d/in.csv" --filter all >"$d/all.txt" || fail "--filter all"
for f in strapdown accmag mahony madgwick robust; do
  grep -q "^$f vs measured" "$d/all.txt" || fail "no $f in --filter all"
done
"$cli" model -i "$d/in.csv" --filter madgwick --out - 2>/dev/null | head -1 | grep -q '^t,qw' ||
  fail "--out -"
# an axis mapping is applied to every vector: the input written in a sensor
# frame with y and z mirrored (gyro, accelerometer and field negated there,
# as text, so exactly), read with --axes x,-y,-z, gives the very estimate
# of the original; read without it, another one
awk -F, -v OFS=, 'NR == 1 {print; next}
  {for (i = 3; i <= 10; i++) if (i != 5 && i != 8 && $i != "") $i = ($i ~ /^-/) ? substr($i, 2) : "-" $i
   print}' "$d/in.csv" >"$d/mirrored.csv"
"$cli" model -i "$d/in.csv" --out "$d/plain.csv" >/dev/null || fail "model on the input"
"$cli" model -i "$d/mirrored.csv" --axes x,-y,-z --out "$d/mapped.csv" >/dev/null || fail "--axes"
"$cli" model -i "$d/mirrored.csv" --out "$d/unmapped.csv" >/dev/null || fail "mirrored input"
[ "$(wc -l <"$d/mapped.csv")" -eq "$((rows + 1))" ] || fail "--axes: output rows"
cmp -s "$d/plain.csv" "$d/mapped.csv" || fail "--axes x,-y,-z on the mirrored input is not the original's estimate"
! cmp -s "$d/plain.csv" "$d/unmapped.csv" || fail "the mirrored input gives the original's estimate without --axes"

# the airframe file: 2.0 kg hovers at the lesson's 0.7032
cat >"$d/af.json" <<'JSON'
{"name": "heavy", "mass_kg": 2.0, "frame": "x", "rotor_count": 4, "arm_m": 0.225}
JSON
"$cli" model --airframe "$d/af.json" >"$d/af.txt" || fail "--airframe"
grep -q 'throttle 0.7032' "$d/af.txt" || { cat "$d/af.txt" >&2; fail "hover throttle of 2 kg"; }
# an x frame has no rotor list to default; its absent propulsor values do
! grep -q 'rotors not in the file' "$d/af.txt" || fail "--airframe names the rotor list of an x frame"
grep -q 'c_T_N_s2 not in the file' "$d/af.txt" || fail "--airframe does not name a defaulted value"
"$cli" model --simulate flight --seconds 5 --airframe "$d/af.json" --out "$d/heavy.csv" \
  >/dev/null || fail "simulate with an airframe"
echo '{"mass_kg": 2.0, "masss": 1}' >"$d/bad.json"
expect 1 'unknown key "masss"' "$cli" model --airframe "$d/bad.json"

# bad input: the line is named, exit 1
head -5 "$d/in.csv" >"$d/broken.csv"
echo "0.05,0.1,abc,0,0,0,-9.8,20,0,43" >>"$d/broken.csv"
expect 1 'line 6' "$cli" model -i "$d/broken.csv" --out "$d/x.csv"
printf 't,gx,gy,gz\n0,0,0,0\n' >"$d/noacc.csv"
expect 1 'ax,ay,az' "$cli" model -i "$d/noacc.csv"
printf 't,qw,qx,qy,qz\n0,2,0,0,0\n' >"$d/badtruth.csv"
expect 1 'norm' "$cli" model -i "$d/in.csv" --truth "$d/badtruth.csv"
expect 1 'No such file' "$cli" model -i "$d/missing.csv"

# bad options: exit 2
expect 2 'unknown filter' "$cli" model -i "$d/in.csv" --filter kalman
expect 2 'one of --input' "$cli" model
expect 2 'truth-frame' "$cli" model -i "$d/in.csv" --truth-frame xyz
expect 2 'axis' "$cli" model -i "$d/in.csv" --axes x,y,y
expect 2 'standard output' "$cli" model -i "$d/in.csv" --out - --json
expect 2 '' "$cli" model --no-such-option
exit 0
