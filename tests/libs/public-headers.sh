#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The libraries' public headers: each library lists them in its meson.build
# (the umbrella first, which includes the others); every other header in
# its folder is private, named *_private.h (plain C) or *-private.h (GLib
# style), and no code outside the folder includes one (tests may: they
# test the insides).
# Usage: public-headers.sh SRCROOT -- SUFFIX PUBLIC.h... [-- SUFFIX PUBLIC.h...]...
root=$1
shift
status=0
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

root=$(cd "$root" && pwd -P) || exit 1
# every include directive outside tests/ and build trees: "FILE HEADER-BASENAME"
for d in "$root"/*/; do
  case "$(basename "$d")" in tests | build* | subprojects) continue ;; esac
  [ -e "$d/meson-info" ] && continue
  find "$d" -type d -name 'build*' -prune -o \( -name '*.c' -o -name '*.h' \) -print
done | xargs grep -H '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' |
  sed -n 's|^\([^:]*\):[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*|\1 \2|p' |
  awk -v root="$root/" '{f = $1; if (index(f, root) == 1) f = substr(f, length(root) + 1);
                         n = split($2, part, "/"); print f, part[n]}' >"$tmp/includes"

check_library() { # SUFFIX PUBLIC...
  suffix=$1
  shift
  dir=$(cd "$(dirname "$1")" && pwd -P)
  rel=${dir#"$root"/}
  umbrella=$(basename "$1")
  : >"$tmp/public"
  for p in "$@"; do
    b=$(basename "$p")
    echo "$b" >>"$tmp/public"
    [ -f "$p" ] || { echo "$rel/meson.build lists $b, which does not exist"; status=1; }
    case "$b" in *private*) echo "$rel/$b is named private but listed as public"; status=1 ;; esac
    if [ "$b" != "$umbrella" ] && ! grep -q "^#include \"$b\"" "$dir/$umbrella"; then
      echo "$rel/$umbrella (the umbrella) does not include $b"
      status=1
    fi
  done
  for h in "$dir"/*.h; do
    b=$(basename "$h")
    grep -qx "$b" "$tmp/public" && continue
    case "$b" in
    *"$suffix") ;;
    *) echo "$rel/$b is not in $rel/meson.build's public headers and not named *$suffix"; status=1 ;;
    esac
    # a private header: only its own folder includes it
    awk -v b="$b" -v dir="$rel/" '$2 == b && index($1, dir) != 1 {print $1}' "$tmp/includes" |
      while read -r user; do echo "$user includes $rel/$b, which is private to $rel"; done >"$tmp/bad"
    if [ -s "$tmp/bad" ]; then
      cat "$tmp/bad"
      status=1
    fi
  done
  nlibs=$((nlibs + 1))
  npublic=$((npublic + $#))
}

nlibs=0
npublic=0
[ "$1" = "--" ] && shift
while [ $# -gt 0 ]; do
  group=""
  suffix=$1
  shift
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    group="$group $1"
    shift
  done
  [ "$1" = "--" ] && shift
  # shellcheck disable=SC2086 # the paths have no blanks (meson's own)
  check_library "$suffix" $group
done
[ "$status" -eq 0 ] && echo "$nlibs libraries, $npublic public headers, no private header reached from outside"
exit $status
