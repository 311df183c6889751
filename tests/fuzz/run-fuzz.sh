#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# A short fuzzing run: fuzz-decoder, seed generator, corpus directory.
set -eu
fuzzer="$1"; seed="$2"; corpus="$3"
mkdir -p "$corpus"
"$seed" "$corpus"
exec "$fuzzer" -runs="${RIGSCOPE_FUZZ_RUNS:-300000}" -max_len=1024 -seed=1 -print_final_stats=1 "$corpus"
