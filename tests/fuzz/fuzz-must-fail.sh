#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# run-fuzz.sh on a harness that crashes on its seed must exit 1: not 0, and
# not 77 (which meson counts as a skipped test, so a crash went unseen).
#   fuzz-must-fail.sh RUN_FUZZ FUZZER WORKDIR
run_fuzz="$1"; fuzzer="$2"; work="$3"
seeds="$work-seeds"
rm -rf "$seeds"
mkdir -p "$seeds"
printf crash > "$seeds/crash"
"$run_fuzz" "$fuzzer" "$work" 100 64 "$seeds" > "$work.log" 2>&1
status=$?
rm -rf "$seeds"
if [ "$status" -ne 1 ]; then
  echo "run-fuzz.sh exited $status on a crashing harness (want 1); its output:"
  cat "$work.log"
  exit 1
fi
grep -q "deadly signal" "$work.log" || { echo "the harness did not crash:"; cat "$work.log"; exit 1; }
echo "a crash fails the test (exit 1)"
