#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Every C source and header is as clang-format leaves it: the plain-C style
# of .clang-format at the top, the GNOME style of gcs/ui/.clang-format and
# tests/ui/.clang-format below them (clang-format picks the nearest file).
# Usage: format.sh SOURCE_ROOT [CLANG_FORMAT]; FIX=1 formats them in place.
set -eu
root="$1"
cf="${2:-clang-format}"
command -v "$cf" >/dev/null 2>&1 || {
  echo "format: $cf is not installed (apt install clang-format; ./dev installs it)" >&2
  exit 1
}
cd "$root"
# the tree's sources, not build trees or scratch folders inside it
files=$(find proto common maths calib gcs firmware-arduino tests \
  \( -name 'build*' -o -name 'meson-*' \) -prune -o \
  \( -name '*.c' -o -name '*.h' \) -type f -print 2>/dev/null | sort)
[ -n "$files" ] || { echo "format: no sources found under $root" >&2; exit 1; }
n=$(echo "$files" | wc -l)
if [ "${FIX:-0}" = 1 ]; then
  # shellcheck disable=SC2086
  "$cf" -i $files
  echo "format: $n files formatted in place"
  exit 0
fi
# one run over all of them: it names each line that would change
# shellcheck disable=SC2086
if ! out=$("$cf" --dry-run --Werror $files 2>&1); then
  echo "$out" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' |
    sort -u | sed 's/^/format: not formatted: /' >&2
  bad=$(echo "$out" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u | wc -l)
  echo "format: $bad of $n files differ from what clang-format makes of them; run" >&2
  echo "  clang-format -i FILE   (or all of them: FIX=1 tests/libs/format.sh .)" >&2
  [ "$bad" -gt 0 ] || echo "$out" | head -5 >&2
  exit 1
fi
echo "format: $n files formatted"
