#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The static libraries' exported symbols: none defined by two libraries (a
# program linking both would pick one silently or fail), and every symbol of
# the rigscope libraries (lib*rs_*.a) under the project's prefix (rs_, or
# _rs_ for what one library shares between its own files).
# Usage: exported-symbols.sh LIB.a...
command -v nm >/dev/null 2>&1 || { echo "SKIP: no nm (binutils)"; exit 77; }
all=$(mktemp)
trap 'rm -f "$all"' EXIT
status=0
# A sanitizer build adds its own instrumentation symbols (__odr_asan.NAME
# beside each global): they are the compiler's, not the library's.
symbols() {
  nm -g --defined-only "$1" 2>/dev/null | awk 'NF == 3 && $2 ~ /^[A-Za-z]$/ && $2 != "U" && $3 !~ /^__(odr_asan|asan_|ubsan_|sanitizer_)/ {print $3}'
}
for lib in "$@"; do
  name=$(basename "$lib")
  symbols "$lib" | awk -v lib="$name" '{print $1, lib}' >>"$all"
  case "$name" in
  librs_*.a)
    bad=$(symbols "$lib" | grep -v '^_\{0,1\}rs_' | sort -u)
    if [ -n "$bad" ]; then
      echo "$name exports names without the rs_ prefix (make them static or prefix them):" $bad
      status=1
    fi ;;
  esac
done
dups=$(awk '{print $1}' "$all" | sort | uniq -d)
for s in $dups; do
  echo "$s is defined in more than one library:" $(awk -v s="$s" '$1 == s {print $2}' "$all")
  status=1
done
[ "$status" -eq 0 ] && echo "$# libraries, $(awk '{print $1}' "$all" | sort -u | wc -l) exported symbols, no clash"
exit $status
