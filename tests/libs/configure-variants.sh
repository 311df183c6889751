#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The project configures with its optional parts turned off, as on a
# machine without avr-gcc/simavr, GTK or clang: each set of options below
# must give a build that meson accepts.
# usage: configure-variants.sh MESON SOURCE-DIR
set -eu
meson=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
n=0
for opts in "-Dfirmware=disabled" "-Dgui=disabled" "-Dfuzz=disabled" \
            "-Dfirmware=disabled -Dgui=disabled -Dfuzz=disabled"; do
  n=$((n + 1))
  # shellcheck disable=SC2086
  if ! "$meson" setup "$tmp/b$n" "$src" $opts >"$tmp/log$n" 2>&1; then
    grep -E "ERROR" "$tmp/log$n" || tail -5 "$tmp/log$n"
    echo "meson setup $opts failed"
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "$n option sets configure"
exit $status
