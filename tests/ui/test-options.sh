#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The real program's command line: --db opens that library, --session
# picks a session in it, --page shows a page; a library that is not there
# is said where the sessions would be.
# usage (under xvfb-run): test-options.sh RIGSCOPE RIGSCOPE-CLI RIG-SIM
set -eu
rigscope=$1
cli=$2
rigsim=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export RIGSCOPE_DEBUG="quit-after=3,screenshot=$tmp/shot.png"
# the default library is not this one: --db must win
export RIGSCOPE_DB="$tmp/elsewhere.db" XDG_DATA_HOME="$tmp/xdg"
"$rigsim" --speed 0 --duration 5 --quiet --capture "$tmp/cap.bin" >/dev/null 2>&1 ||
  { echo "rig-sim could not make a capture"; exit 1; }
"$cli" import --db "$tmp/lib.db" "$tmp/cap.bin" >/dev/null
"$cli" import --db "$tmp/lib.db" "$tmp/cap.bin" --again >/dev/null
out=$("$rigscope" --db "$tmp/lib.db" --session 1 --page replay 2>"$tmp/err" || true)
echo "$out"
echo "$out" | grep -q '^page: replay$' || { cat "$tmp/err"; echo "not on the replay page"; exit 1; }
echo "$out" | grep -q '^replay: 2 sessions, session 1 open$' || { echo "--db or --session not taken"; exit 1; }
echo "$out" | grep -q '^banner: $' || { echo "a banner where none was due"; exit 1; }
out=$("$rigscope" --db "$tmp/lib.db" --session last --page model 2>>"$tmp/err" || true)
echo "$out" | grep -q '^page: model$' || { echo "not on the model page"; exit 1; }
echo "$out" | grep -q '^replay: 2 sessions, session 2 open$' || { echo "--session last not taken"; exit 1; }
out=$("$rigscope" --db "$tmp/none.db" --page replay 2>>"$tmp/err" || true)
echo "$out" | grep -q "^replay list: There is no library at $tmp/none.db yet" || { echo "$out"; echo "a missing --db not said"; exit 1; }
# usage errors: said, status 2, no window
for bad in "--page bogus" "--scenario bogus --sim" "--baud -5"; do
  # shellcheck disable=SC2086
  "$rigscope" $bad >"$tmp/out" 2>"$tmp/err" && { echo "rigscope $bad succeeded"; exit 1; }
  st=$?
  [ "$st" -eq 2 ] || { cat "$tmp/err"; echo "rigscope $bad exited $st, wanted 2"; exit 1; }
  grep -q "^rigscope: " "$tmp/err" || { echo "rigscope $bad did not say why"; exit 1; }
done
# the scenarios rigscope offers are rig-sim's own list: every name in
# rig-sim --help's list is named by rigscope's refusal
"$rigscope" --scenario bogus --sim 2>"$tmp/err" >/dev/null || true
"$rigsim" --help | awk '/--scenario NAME/ {f = 1; next} f && /^  --/ {f = 0} f {print $1}' >"$tmp/names"
[ "$(wc -l <"$tmp/names")" -ge 5 ] || { cat "$tmp/names"; echo "rig-sim --help lists no scenarios"; exit 1; }
while read -r name; do
  grep -q "$name" "$tmp/err" || { cat "$tmp/err"; echo "rigscope does not offer rig-sim's scenario $name"; exit 1; }
done <"$tmp/names"
