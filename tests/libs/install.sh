#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# `meson install` into a scratch root puts what a packaged rigscope needs
# where it is looked for: the programs, the firmware rig-sim runs, and the
# desktop files (entry, metainfo, icon, settings schema).
# usage: install.sh MESON BUILD-DIR WANT...   (WANT: paths under the prefix)
set -eu
meson=$1
build=$2
shift 2
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
"$meson" install -C "$build" --destdir "$root" --no-rebuild --quiet >"$root.log" 2>&1 ||
  { cat "$root.log"; rm -f "$root.log"; echo "meson install failed"; exit 1; }
rm -f "$root.log"
missing=0
for want in "$@"; do
  found=$(find "$root" -path "*/$want" | head -1)
  if [ -z "$found" ]; then
    echo "not installed: $want"
    missing=1
  fi
done
[ "$missing" -eq 0 ] && echo "$# files installed where they are looked for"
exit $missing
