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
