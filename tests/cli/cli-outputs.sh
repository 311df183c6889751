#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Outputs never replace what they should write into: --out/--output into a
# FIFO, a descriptor (/dev/fd/N, as a process substitution gives),
# /dev/stdout and a character device are written into and stay what they
# are; a regular file is replaced whole, keeping its mode and a symbolic
# link to it; and every command that prints to standard output exits 1
# with a message when that output is lost (> /dev/full).
# usage: cli-outputs.sh CLI CALIB-GEN AF-TESTDATA [CLI-CAPTURE]
set -u
cli=$1 calib_gen=$2 af=$3 capture=${4:-}
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
. "$(dirname "$0")/../cli-expect.sh"

"$cli" model --simulate tumble --seconds 5 --out "$d/in.csv" >/dev/null || fail "simulate"
"$calib_gen" mag >"$d/mag.csv" && "$af" log lesson >"$d/lesson.csv" && "$af" parts >"$d/parts.json" ||
  fail "generating the inputs"
"$cli" fit motor -i "$d/lesson.csv" --json >"$d/fits.json" || fail "fit motor"
writers="model fit airframe calibrate"
db="$d/lib.db"
if [ -n "$capture" ]; then
  "$capture" "$d/cap.bin" 20 || fail "cli-capture"
  "$cli" import "$d/cap.bin" --db "$db" >/dev/null || fail "import"
  writers="$writers export"
fi

# holds GOT REF: GOT begins or ends with REF's bytes
holds() {
  n=$(wc -c <"$2")
  head -c "$n" "$1" | cmp -s - "$2" || tail -c "$n" "$1" | cmp -s - "$2"
}

# the writers, each into OUT: what a regular file gets is the reference
writer() { # NAME OUT
  case $1 in
  model) "$cli" model -i "$d/in.csv" --out "$2" ;;
  fit) "$cli" fit motor -i "$d/lesson.csv" --out "$2" ;;
  airframe) "$cli" airframe -p "$d/parts.json" -f "$d/fits.json" --out "$2" ;;
  calibrate) "$cli" calibrate mag -i "$d/mag.csv" --unit uT --output "$2" ;;
  export) "$cli" export last --db "$db" --kind mag --csv "$2" ;;
  esac
}
for w in $writers; do
  writer $w "$d/$w.ref" >/dev/null 2>"$d/err" || { cat "$d/err" >&2; fail "$w into a file"; }
  [ -s "$d/$w.ref" ] || fail "$w wrote nothing"

  # a FIFO: read on the other side, still a FIFO afterwards
  mkfifo "$d/fifo"
  cat "$d/fifo" >"$d/$w.fifo" &
  reader=$!
  writer $w "$d/fifo" >/dev/null 2>"$d/err" || { kill $reader; cat "$d/err" >&2; fail "$w into a FIFO"; }
  [ -p "$d/fifo" ] || { kill $reader; fail "$w replaced the FIFO with a file"; }
  wait $reader
  cmp -s "$d/$w.ref" "$d/$w.fifo" || fail "$w: the FIFO's reader got other bytes"
  rm -f "$d/fifo"

  # a descriptor of a pipe, as a process substitution gives it
  { writer $w /dev/fd/3 3>&1 >/dev/null 2>"$d/err" || echo "exit $?" >"$d/$w.fdrc"; } | cat >"$d/$w.fd"
  [ ! -e "$d/$w.fdrc" ] || { cat "$d/err" >&2; fail "$w into /dev/fd/3: $(cat "$d/$w.fdrc")"; }
  cmp -s "$d/$w.ref" "$d/$w.fd" || fail "$w into /dev/fd/3 (a pipe) lost bytes"

  # a descriptor of a regular file: that file replaced, /dev left alone
  writer $w /dev/fd/3 3>"$d/$w.fdfile" >/dev/null 2>"$d/err" || { cat "$d/err" >&2; fail "$w into /dev/fd/3 (a file)"; }
  cmp -s "$d/$w.ref" "$d/$w.fdfile" || fail "$w into /dev/fd/3 (a file): not the bytes"
  [ -z "$(ls -A /dev | grep "^\.fd\|^\.[0-9]")" ] || fail "$w left a file in /dev"

  # /dev/stdout, redirected to a file and into a pipe: the file's bytes
  # arrive whole, before or after what the command prints beside them
  writer $w /dev/stdout >"$d/$w.stdout" 2>"$d/err" || { cat "$d/err" >&2; fail "$w --out /dev/stdout"; }
  holds "$d/$w.stdout" "$d/$w.ref" || fail "$w --out /dev/stdout > file: not the file's bytes"
  writer $w /dev/stdout 2>/dev/null | cat >"$d/$w.pipe"
  holds "$d/$w.pipe" "$d/$w.ref" || fail "$w --out /dev/stdout | cat: not the file's bytes"

  # a regular file is replaced whole: its mode and a link to it are kept,
  # no temporary file is left beside it
  mkdir "$d/reg"
  echo old >"$d/reg/target" && chmod 640 "$d/reg/target" && ln -s target "$d/reg/link"
  writer $w "$d/reg/link" >/dev/null 2>"$d/err" || { cat "$d/err" >&2; fail "$w through a link"; }
  [ -L "$d/reg/link" ] || fail "$w replaced the symbolic link"
  cmp -s "$d/reg/target" "$d/$w.ref" || fail "$w: the link's target does not hold the output"
  [ "$(stat -c %a "$d/reg/target")" = 640 ] || fail "$w changed the file's mode"
  [ "$(ls -A "$d/reg" | wc -l)" -eq 2 ] || fail "$w left a file behind: $(ls -A "$d/reg")"
  rm -rf "$d/reg"

  # a character device stays one (a node of our own: never the real ones)
  if [ "$(id -u)" -eq 0 ] && mknod "$d/null" c 1 3 2>/dev/null && mknod "$d/full" c 1 7; then
    writer $w "$d/null" >/dev/null 2>"$d/err"
    rc=$?
    [ -c "$d/null" ] || fail "$w replaced a character device (null) with a file"
    if [ $rc -ne 0 ] && ! grep -q "Permission denied" "$d/err"; then # a nodev mount refuses
      cat "$d/err" >&2
      fail "$w into a copy of /dev/null exited $rc"
    fi
    writer $w "$d/full" >/dev/null 2>"$d/err"
    rc=$?
    [ -c "$d/full" ] || fail "$w replaced a character device (full) with a file"
    [ $rc -eq 1 ] || fail "$w into a copy of /dev/full exited $rc"
    grep -q "Permission denied\|No space left" "$d/err" || { cat "$d/err" >&2; fail "$w: full device message"; }
    rm -f "$d/null" "$d/full"
    devices=yes
  else
    devices="skipped (not root: no device node of our own to write into)"
  fi
done
echo "character devices: $devices"

# a missing folder, a folder as the file: the reason, exit 1, nothing made
expect 1 "no folder" "$cli" model -i "$d/in.csv" --out "$d/none/x.csv"
expect 1 "give a file" "$cli" model -i "$d/in.csv" --out "$d"

# every command printing to standard output: > /dev/full is an error
full() { # what it prints, the command...
  "$@" >/dev/full 2>"$d/err"
  rc=$?
  [ $rc -eq 1 ] || { cat "$d/err" >&2; fail "$* > /dev/full exited $rc"; }
  grep -q "standard output\|Could not write -" "$d/err" || { cat "$d/err" >&2; fail "$*: no message"; }
  grep -q "No space left\|disk full" "$d/err" || { cat "$d/err" >&2; fail "$*: the reason is not named"; }
  [ "$(grep -c "standard output" "$d/err")" -le 1 ] || { cat "$d/err" >&2; fail "$*: said twice"; }
}
"$cli" calibrate mag -i "$d/mag.csv" --unit uT --output "$d/mag.json" >/dev/null || fail "calibrate"
full "$cli" version
full "$cli" --help
full "$cli" heading --calib "$d/mag.json" -i "$d/mag.csv"
full "$cli" fit motor -i "$d/lesson.csv"
full "$cli" fit motor -i "$d/lesson.csv" --json
full "$cli" calibrate mag -i "$d/mag.csv" --unit uT
full "$cli" calibrate mag -i "$d/mag.csv" --unit uT --json
full "$cli" model -i "$d/in.csv"
full "$cli" model -i "$d/in.csv" --json
full "$cli" model -i "$d/in.csv" --out -
full "$cli" model --simulate still --seconds 2 --out -
full "$cli" model --airframe "$d/airframe.ref"
full "$cli" airframe -p "$d/parts.json" -f "$d/fits.json" --out -
full "$cli" airframe -p "$d/parts.json" -f "$d/fits.json" --out "$d/a.json"
# an output much larger than stdio's buffer
{ cat "$d/mag.csv"; for i in 1 2 3 4 5 6 7; do tail -n +2 "$d/mag.csv"; done; } >"$d/big.csv"
full "$cli" heading --calib "$d/mag.json" -i "$d/big.csv"
if [ -n "$capture" ]; then
  full "$cli" ports
  full "$cli" sessions --db "$db"
  full "$cli" sessions --db "$db" --json
  full "$cli" info last --db "$db"
  full "$cli" info last --db "$db" --json
  full "$cli" replay last --db "$db" --fast
  full "$cli" replay last --db "$db" --speed 50 --kinds status
  full "$cli" export last --db "$db" --csv -
  full "$cli" import "$d/cap.bin" --db "$db" --again
fi
echo ok
