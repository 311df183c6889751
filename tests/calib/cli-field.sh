#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope-cli field: the World Magnetic Model from the command line.
#   cli-field.sh CLI SCRATCH-DIR REFERENCE-CSV
set -u
cli=$1 d=$2 ref=$3
mkdir -p "$d" || exit 1
. "$(dirname "$0")/../cli-expect.sh"
unset RIGSCOPE_LOCATION RIGSCOPE_WMM

# every tenth reference row through the command line, as JSON: within half
# the rounding of the values (0.05 nT, 0.005 deg)
n=0
tail -n +2 "$ref" | awk 'NR % 10 == 1' > "$d/rows"
while IFS=, read -r year hkm lat lon x y z h f incl decl; do
  hm=$(awk -v k="$hkm" 'BEGIN { print k * 1000 }')
  "$cli" field --lat "$lat" --lon "$lon" --height-m "$hm" --date "$year" --json > "$d/f.json" ||
    fail "field --lat $lat --lon $lon --date $year: exit $?"
  for kv in "north_nT $x 0.0501" "east_nT $y 0.0501" "down_nT $z 0.0501" "horizontal_nT $h 0.0501" \
            "total_nT $f 0.0501" "inclination_deg $incl 0.00501" "declination_deg $decl 0.00501"; do
    set -- $kv
    got=$(json_num "$1" "$d/f.json")
    awk -v g="$got" -v r="$2" -v t="$3" 'BEGIN { e = g - r; exit !(e <= t && -e <= t) }' ||
      fail "$lat,$lon,$hkm km,$year: $1 = $got, reference $2"
  done
  n=$((n + 1))
done < "$d/rows"
[ "$n" -ge 13 ] || fail "only $n reference rows read"
echo "field: $n reference rows through the CLI agree"

# the text form, the location from the environment
RIGSCOPE_LOCATION=51.5,-0.1 "$cli" field --date 2025-01-01 > "$d/text" || fail "field from \$RIGSCOPE_LOCATION"
grep -q "^declination  *0.92 deg (east" "$d/text" || fail "text: $(cat "$d/text")"
grep -q "^total intensity  *49065.8 nT" "$d/text" || fail "text: $(cat "$d/text")"
"$cli" field --location 51.5,-0.1 --date 2025-01-01 | cmp -s - "$d/text" || fail "--location differs"

# outside 2025.0 .. 2030.0: the field, a warning, exit 0; the JSON says valid false
"$cli" field --lat 10 --lon 10 --date 2031-06-01 --json > "$d/late.json" 2> "$d/late.err" ||
  fail "late date: exit $?"
grep -q "outside WMM-2025's validity (2025.0 to 2030.0)" "$d/late.err" || fail "no validity warning"
grep -q '"valid": false' "$d/late.json" || fail "late date valid"
grep -q '"valid": true' "$d/f.json" || fail "a reference date not valid"

# usage errors: exit 2 with what to give
expect 2 "needs a place" "$cli" field
expect 2 "both --lat and --lon" "$cli" field --lat 10
expect 2 "YYYY-MM-DD" "$cli" field --lat 10 --lon 10 --date 2025-13-01
expect 2 "latitude 95" "$cli" field --location 95,0
expect 2 "RIGSCOPE_LOCATION" env RIGSCOPE_LOCATION=somewhere "$cli" field
expect 2 "not both" "$cli" field --location 1,2 --lat 1 --lon 2
# no model file: exit 1, saying where to get one
expect 1 "RIGSCOPE_WMM" env RIGSCOPE_WMM="$d/none.COF" "$cli" field --lat 1 --lon 2
printf 'not a model\n' > "$d/bad.COF"
expect 1 "is not a World Magnetic Model coefficient file" env RIGSCOPE_WMM="$d/bad.COF" "$cli" field --lat 1 --lon 2
echo "field: warnings and errors as documented"
