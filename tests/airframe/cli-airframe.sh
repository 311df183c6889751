#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope-cli fit motor and airframe end to end on generated logs: the
# lesson's parameters come back, the airframe file is written, and bad
# input gives its exit code and reason.
# usage: cli-airframe.sh RIGSCOPE_CLI AF_TESTDATA
set -u
cli=$1
gen=$2
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
. "$(dirname "$0")/../cli-expect.sh"

"$gen" log lesson >"$d/lesson.csv" || fail "generating the lesson log"
"$cli" fit motor --input "$d/lesson.csv" --json >"$d/fits.json" || fail "fit motor on the lesson log"
"$gen" check "$d/fits.json" || fail "the lesson's parameters did not come back"
grep -q '"step"' "$d/fits.json" || fail "no step fit in the JSON"

# the seed 003 rig: percent, rpm, scale grams on levers; a throttle window
"$gen" log rig >"$d/rig.csv" || fail "generating the rig log"
"$cli" fit motor -i "$d/rig.csv" --thrust-lever 0.1,0.2 --torque-arm 0.05 --low 30 --high 70 \
  --out "$d/rig.json" >"$d/rig.txt" || fail "fit motor on the rig log"
grep -q 'throttle 30 % .. 70 %' "$d/rig.txt" || fail "the window is not reported"
"$gen" check "$d/rig.json" || fail "the rig log's parameters did not come back"

# one kind only, text output
"$cli" fit motor -i "$d/lesson.csv" --kind step >"$d/step.txt" || fail "fit --kind step"
grep -q '^step' "$d/step.txt" || fail "no step line"
! grep -q '^speed' "$d/step.txt" || fail "--kind step also fitted speed"

# scale readings by hand, one row per level: steady fits only; the step fit
# is skipped unless asked for
printf 't,throttle,rpm,thrust_g\n1,30,2400,160\n2,40,3500,330\n3,50,4600,560\n4,60,5700,860\n5,70,6800,1230\n6,80,7900,1650\n' >"$d/manual.csv"
"$cli" fit motor -i "$d/manual.csv" --settle 0 >"$d/manual.txt" || fail "fit on a table of levels"
grep -q '^step *skipped' "$d/manual.txt" || fail "the step fit is not marked skipped"
grep -q '^thrust .*c_T = 2.37' "$d/manual.txt" || fail "no thrust fit on the table"
expect 1 "none usable" "$cli" fit motor -i "$d/manual.csv" --settle 0 --kind step

# usage errors: 2
expect 2 "fit motor needs --input" "$cli" fit motor
expect 2 "say what to fit" "$cli" fit
expect 2 "unknown --kind" "$cli" fit motor -i "$d/lesson.csv" --kind speed,bogus
expect 2 "throttle-unit" "$cli" fit motor -i "$d/lesson.csv" --throttle-unit furlongs
expect 2 "B,H" "$cli" fit motor -i "$d/lesson.csv" --thrust-lever 0.1
# runtime errors: 1, with the reason
expect 1 "No such file" "$cli" fit motor -i "$d/nothing.csv"
expect 1 "lever arm L" "$cli" fit motor -i "$d/rig.csv"
printf 't,throttle,rpm\n0,0.5,5000\n0.01,0.5,5000\n0.02,x,5000\n' >"$d/bad.csv"
expect 1 "line 4" "$cli" fit motor -i "$d/bad.csv"
awk -F, 'NR == 1 || $2 == 0.4' "$d/lesson.csv" >"$d/one.csv"
expect 1 "only 1 throttle level" "$cli" fit motor -i "$d/one.csv" --kind speed
expect 1 "throttle never changes" "$cli" fit motor -i "$d/one.csv" --kind step
# a failed fit still writes the others, and says which failed
"$cli" fit motor -i "$d/rig.csv" --thrust-lever 0.1,0.2 --torque-arm 0.05 --kind speed,speed_duty \
  --high 30 --json >"$d/part.json" 2>"$d/err"
[ $? -eq 1 ] || fail "a failed fit must exit 1"
grep -q '"C_R"' "$d/part.json" || fail "the fit that worked was not written"
grep -q '"speed_duty": "only 2 throttle levels' "$d/part.json" || fail "the failure is not in the JSON"

# airframe: parts + fits -> the airframe file
"$gen" parts >"$d/parts.json" || fail "generating the parts file"
"$cli" airframe --parts "$d/parts.json" --fit "$d/fits.json" --out "$d/a.json" >"$d/a.txt" 2>"$d/err" \
  || { cat "$d/err" >&2; fail "airframe"; }
grep -q 'mass 1.2 kg' "$d/a.txt" || fail "airframe mass"
grep -q 'C_R .*(fit)' "$d/a.txt" || fail "C_R not from the fit"
grep -q 'warning: J_RP not measured' "$d/err" || fail "no warning for the default J_RP"
grep -q '"T_m_s"' "$d/a.json" || fail "no T_m in the airframe file"
# the model loads it and flies it (rigscope-cli model, gcs/model's loader)
hover=$(sed -n 's/.*hover throttle \([0-9.]*\).*/\1/p' "$d/a.txt")
[ -n "$hover" ] || fail "no hover throttle in the airframe summary"
"$cli" model --airframe "$d/a.json" >"$d/m.txt" 2>"$d/err" || { cat "$d/err" >&2; fail "model --airframe refused the file"; }
grep -q "mass 1.2 kg" "$d/m.txt" || fail "the model read another mass"
grep -q "throttle $hover" "$d/m.txt" || fail "the model's hover throttle is not $hover"
"$cli" model --simulate flight --seconds 3 --airframe "$d/a.json" --out "$d/fl.csv" \
  --truth-out "$d/fl-truth.csv" >/dev/null 2>"$d/err" || { cat "$d/err" >&2; fail "model --simulate flight"; }
[ "$(wc -l <"$d/fl.csv")" -gt 200 ] || fail "the flight wrote too few samples"

# to standard output
"$cli" airframe -p "$d/parts.json" -f "$d/fits.json" -o - >"$d/a2.json" 2>/dev/null || fail "airframe -o -"
cmp -s "$d/a.json" "$d/a2.json" || fail "the file and standard output differ"
expect 2 "needs --parts" "$cli" airframe --out "$d/x.json"
expect 1 "No such file" "$cli" airframe --parts "$d/none.json" --out "$d/x.json"
expect 1 "not a motor fits file" "$cli" airframe --parts "$d/parts.json" --fit "$d/parts.json" --out "$d/x.json"
expect 1 "C_R is given twice" "$cli" airframe -p "$d/parts.json" -f "$d/fits.json" -f "$d/rig.json" -o "$d/x.json"
sed 's/"g_cm"/"si"/' "$d/parts.json" >"$d/si.json"
expect 1 "cannot hover" "$cli" airframe -p "$d/si.json" -f "$d/fits.json" -o "$d/x.json"
[ ! -e "$d/x.json" ] || fail "a refused airframe was written"
echo "ok"
