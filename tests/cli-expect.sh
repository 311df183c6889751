# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the command-line tests (sh): fail, and expect a command's exit
# status and message. The test sets d, its scratch folder, first.

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect CODE NEEDLE CMD...: exit status CODE and NEEDLE in stderr
expect() {
  code=$1 needle=$2
  shift 2
  "$@" >"$d/out" 2>"$d/err"
  got=$?
  [ "$got" -eq "$code" ] || { cat "$d/err" >&2; fail "$* exited $got, wanted $code"; }
  grep -q -- "$needle" "$d/err" || { cat "$d/err" >&2; fail "$* did not say '$needle'"; }
}

# json_num KEY FILE: the number of "KEY": in a pretty-printed JSON file
json_num() { sed -n "s/^ *\"$1\": \([-0-9.e+]*\),*$/\1/p" "$2"; }

# truth_heading FILE: the heading RMS against the truth in 'model --json'
truth_heading() {
  awk '/"vs_truth"/ { t = 1 } t && /"heading_rms_deg"/ { gsub(/[^0-9.e+-]/, "", $2); print $2; exit }' "$1"
}

# sim ARGS: rig-sim ($sim); libsimavr's ELF loader leaks by design, which
# is not what these tests test
sim() { ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" "$sim" "$@"; }
