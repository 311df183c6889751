#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Messages that lead somewhere: each case the outside check found answered
# with the wrong reason, a raw GLib or SQLite sentence, or a figure that
# says nothing, now says what is wrong and what to do; text from files and
# libraries (notes, CSV header names, airframe names) reaches the terminal
# with its control characters escaped, and a NUL in a name is refused.
# (The silent link and the older library are tests/core's link-silence and
# store tests.)
# usage: cli-messages.sh CLI CALIB-GEN AF-TESTDATA [CLI-CAPTURE]
set -u
cli=$1 calib_gen=$2 af=$3 capture=${4:-}
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
. "$(dirname "$0")/../cli-expect.sh"
esc=$(printf '\033')
# no_raw_controls FILE...: no ESC or other C0 control but tab and newline
no_raw_controls() {
  ! LC_ALL=C grep -q "$(printf '[\001-\010\013-\037\177]')" "$@"
}

"$calib_gen" gyro >"$d/gyro.csv" && "$calib_gen" mag >"$d/mag.csv" || fail "calib-gen"

# calibrate gyro reads the gyro: an empty magnetometer column beside it is no error
awk -F, -v OFS=, 'NR > 1 {$2 = $3 = $4 = ""} {print}' "$d/gyro.csv" >"$d/gyro-mx.csv"
sed -n 2p "$d/gyro-mx.csv" | grep -q '^[0-9.]*,,,' || fail "could not empty the mx column"
"$cli" calibrate gyro -i "$d/gyro-mx.csv" >"$d/out" 2>"$d/err" ||
  { cat "$d/err" >&2; fail "calibrate gyro refused an empty, unused mx column"; }
# too few readings is not "the rig moved during 0 of 10 readings"
head -11 "$d/gyro.csv" >"$d/gyro10.csv"
expect 1 "only 10 readings where at least 219 are needed" "$cli" calibrate gyro -i "$d/gyro10.csv"
! grep -q "moved during 0" "$d/err" || fail "still says the rig moved"

# a min/max fit solves no system: no "condition nan"
"$cli" calibrate mag -i "$d/mag.csv" --unit uT --method minmax >"$d/minmax.txt" 2>/dev/null
grep -q "residual" "$d/minmax.txt" || fail "no minmax summary"
! grep -qi "nan" "$d/minmax.txt" || fail "the minmax summary shows nan: $(grep -i nan "$d/minmax.txt")"

# an offset of 1e308 is named as what it is, not as "not an array of 3 numbers"
"$cli" calibrate mag -i "$d/mag.csv" --unit uT --output "$d/mag.json" >/dev/null || fail "calibrate"
awk '/"offset"/ {sub(/\[[^]]*\]/, "[1e308, 0, 0]")} {print}' "$d/mag.json" >"$d/huge.json"
grep -q '1e308' "$d/huge.json" || fail "could not make the offset huge"
expect 1 '"offset" holds 1e+308, beyond any sensor' "$cli" heading --calib "$d/huge.json" -i "$d/mag.csv"

# a CSV header with control characters: the message quotes it escaped
printf 't,\033]0;owned\007mx,my\n0,1,2\n' >"$d/hostile.csv"
expect 1 "column" "$cli" calibrate mag -i "$d/hostile.csv"
grep -q '\\x1b' "$d/err" || { cat "$d/err" >&2; fail "the header's ESC is not shown escaped"; }
no_raw_controls "$d/err" || fail "a raw control character reached the terminal"

# airframe names: escaped when shown, a NUL refused
"$af" parts >"$d/parts.json" || fail "af-testdata parts"
sed 's/"name": *"[^"]*"/"name": "red\\u001b[31m\\u0007"/' "$d/parts.json" >"$d/parts-esc.json"
grep -q 'u001b' "$d/parts-esc.json" || fail "could not put the name in the parts file"
"$cli" airframe -p "$d/parts-esc.json" --out "$d/esc.json" >"$d/out" 2>/dev/null || fail "airframe"
grep -q 'airframe "red\\x1b\[31m\\x07"' "$d/out" || { cat "$d/out" >&2; fail "airframe: the name not escaped"; }
no_raw_controls "$d/out" || fail "airframe printed a raw control character"
"$cli" model --airframe "$d/esc.json" >"$d/out" 2>/dev/null || fail "model --airframe"
grep -q 'red\\x1b' "$d/out" && no_raw_controls "$d/out" || fail "model --airframe: the name not escaped"
sed 's/"name": *"[^"]*"/"name": "a\\u0000b"/' "$d/parts.json" >"$d/parts-nul.json"
expect 1 "NUL character" "$cli" airframe -p "$d/parts-nul.json" --out "$d/x.json"
sed 's/"name": *"[^"]*"/"name": "a\\u0000b"/' "$d/esc.json" >"$d/af-nul.json"
expect 1 "NUL character" "$cli" model --airframe "$d/af-nul.json"

# bad UTF-8 in an option: which option, not GLib's "Invalid byte sequence"
expect 2 "the value of --note is not UTF-8 text ('bad\\\\xff')" \
  "$cli" import "$d/none.bin" --note "$(printf 'bad\377')"
! grep -q "Invalid byte sequence" "$d/err" || fail "GLib's words are still shown"

if [ -n "$capture" ]; then
  "$capture" "$d/cap.bin" 5 || fail "cli-capture"
  db="$d/lib.db"
  # a folder is no capture (reading it failed without a reason)
  mkdir "$d/captures"
  expect 1 "is a folder: give a capture file" "$cli" import "$d/captures" --db "$db"
  [ ! -e "$db" ] || fail "importing a folder made a library"
  # notes with control characters: shown escaped
  "$cli" import "$d/cap.bin" --db "$db" --note "$(printf 'bench %s[2J%s]0;x\a run' "$esc" "$esc")" \
    >/dev/null || fail "import"
  "$cli" sessions --db "$db" >"$d/sessions.txt" || fail "sessions"
  grep -q 'bench \\x1b\[2J\\x1b\]0;x\\x07 run' "$d/sessions.txt" || { cat "$d/sessions.txt" >&2; fail "sessions: the note not escaped"; }
  "$cli" info last --db "$db" >"$d/info.txt" || fail "info"
  grep -q 'notes *bench \\x1b' "$d/info.txt" || fail "info: the note not escaped"
  no_raw_controls "$d/sessions.txt" "$d/info.txt" || fail "a raw control character reached the terminal"
  "$cli" sessions --db "$db" --json | grep -q 'bench \\u001b\[2J' || fail "the JSON lost the note's ESC"
  # an import names no baud unless told one: not "at 0 baud"
  ! grep -q "0 baud" "$d/info.txt" || fail "info says 0 baud"
  grep -q "baud not recorded" "$d/info.txt" || fail "info does not say the baud is unknown"
  # --from nan is about --from, not --kind
  expect 2 "--from and --to take a rig time in seconds" "$cli" export last --db "$db" --csv - --from nan
  # a new library in a folder that cannot be written: not "No such file or directory"
  mkdir "$d/ro" && chmod 555 "$d/ro" && chmod 755 "$d" && chmod 644 "$d/cap.bin"
  if [ "$(id -u)" -eq 0 ]; then
    as="setpriv --reuid=65534 --regid=65534 --clear-groups"
  else
    as=""
  fi
  $as "$cli" import "$d/cap.bin" --db "$d/ro/new.db" >"$d/out" 2>"$d/err"
  [ $? -eq 1 ] || { cat "$d/err" >&2; fail "a library was made in a read-only folder"; }
  grep -q "the folder $d/ro cannot be written" "$d/err" || { cat "$d/err" >&2; fail "read-only folder message"; }
  ! grep -q "No such file" "$d/err" || fail "still says No such file or directory"
fi
echo ok
