#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# A bounded fuzzing run for the suite:
#   run-fuzz.sh FUZZER WORKDIR RUNS MAX_LEN SEED...
# Each SEED is a directory whose files are copied into the corpus, the
# same as dir=PATH where the directory may be missing, or a command line
# "PROGRAM ARG..." (one argument, split on blanks) that is run with the
# corpus directory appended. The corpus starts afresh each time so
# a run does the same work; RIGSCOPE_FUZZ_RUNS overrides RUNS (0: until
# stopped) and RIGSCOPE_FUZZ_TIME adds a time limit in seconds, for longer
# campaigns by hand.
set -eu
fuzzer="$1"; work="$2"; runs="$3"; max_len="$4"
shift 4
corpus="$work/corpus"
rm -rf "$work"
mkdir -p "$corpus" "$work/artifacts"
for seed in "$@"; do
  case "$seed" in
    dir=*) # a folder that may not exist (no regressions yet)
      d="${seed#dir=}"
      if [ -d "$d" ] && [ -n "$(ls "$d")" ]; then cp "$d"/* "$corpus"/; fi
      continue;;
  esac
  if [ -d "$seed" ]; then
    cp "$seed"/* "$corpus"/
  else
    # shellcheck disable=SC2086 # a command line by design
    $seed "$corpus"
  fi
done
runs="${RIGSCOPE_FUZZ_RUNS:-$runs}"
[ "$runs" != 0 ] || runs=-1 # libFuzzer's "no limit"
set -- -runs="$runs" -max_len="$max_len" -seed=1 -print_final_stats=1 -error_exitcode=1 -timeout_exitcode=1 \
  -artifact_prefix="$work/artifacts/"
[ -z "${RIGSCOPE_FUZZ_TIME:-}" ] || set -- "$@" -max_total_time="$RIGSCOPE_FUZZ_TIME"
echo "corpus: $(ls "$corpus" | wc -l) seed inputs"
exec "$fuzzer" "$@" "$corpus"
