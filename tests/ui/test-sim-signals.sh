#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The emulated rig never outlives the window: `rigscope --sim` sent
# SIGTERM, SIGINT or SIGHUP closes as its window's close button does (exit
# 0, the emulated rig stopped and reaped, its link gone); killed outright
# (SIGKILL), its rig-sim ends by itself (it asks for SIGTERM when its parent
# dies). A rig-sim was found orphaned 20 minutes after a SIGTERM.
# usage: test-sim-signals.sh RIGSCOPE
# meson defines this test only when it builds rig-sim, and names it and its
# firmware in RS_RIG_SIM and RS_RIG_SIM_FIRMWARE: either missing fails.
set -u
rigscope=$1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
for part in "${RS_RIG_SIM:-}" "${RS_RIG_SIM_FIRMWARE:-}"; do
  [ -n "$part" ] || fail "RS_RIG_SIM and RS_RIG_SIM_FIRMWARE are not set (meson test sets them)"
  [ -e "$part" ] || fail "$part is not there, though meson built it for this test"
done
export RIGSCOPE_DB="$tmp/lib.db"

# gone: no such process, or one that has ended and waits to be reaped
gone() {
  st=$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null)
  [ -z "$st" ] || [ "$st" = Z ]
}

# start rigscope --sim on link $1; sets r (rigscope) and s (its rig-sim)
start() {
  RIGSCOPE_LINK="$1" "$rigscope" --sim >"$tmp/out" 2>"$tmp/err" &
  r=$!
  s=
  for _ in $(seq 600); do # polled, 60 s at most
    s=$(pgrep -P "$r" -x rig-sim | head -1)
    [ -n "$s" ] && [ -e "$1" ] && return 0
    gone "$r" && break
    sleep 0.1
  done
  cat "$tmp/out" "$tmp/err" >&2
  fail "rigscope --sim did not start its rig-sim ($RS_RIG_SIM) on $1"
}

# rigscope ($1) holds the emulated rig's link ($2) open: connected
connected() {
  pty=$(readlink "$2") || return 1
  for f in /proc/"$1"/fd/*; do
    [ "$(readlink "$f" 2>/dev/null)" = "$pty" ] && return 0
  done
  return 1
}

for sig in TERM INT HUP; do
  start "$tmp/rig-$sig"
  for _ in $(seq 600); do connected "$r" "$tmp/rig-$sig" && break; sleep 0.1; done
  connected "$r" "$tmp/rig-$sig" || fail "SIG$sig: rigscope did not connect to $tmp/rig-$sig"
  kill -"$sig" "$r"
  # it must close by itself (polled, 60 s at most: the bound only keeps a
  # hung window from holding the test until meson's timeout)
  for _ in $(seq 600); do gone "$r" && break; sleep 0.1; done
  gone "$r" || { kill -9 "$r"; fail "SIG$sig: rigscope did not close in 60 s"; }
  wait "$r"
  rc=$?
  gone "$s" || { kill "$s"; fail "SIG$sig: rig-sim $s left running (rigscope exited $rc)"; }
  [ "$rc" -eq 0 ] || { cat "$tmp/err" >&2; fail "SIG$sig: rigscope exited $rc, not as a closed window (0)"; }
  [ ! -e "$tmp/rig-$sig" ] || fail "SIG$sig: the emulated rig's link $tmp/rig-$sig is left"
  echo "SIG$sig: closed, rig-sim stopped"
done

# killed outright: nothing of rigscope runs, and rig-sim goes by itself
start "$tmp/rig-KILL"
kill -9 "$r"
wait "$r" 2>/dev/null
for _ in $(seq 600); do # polled, 60 s at most
  gone "$s" && break
  sleep 0.1
done
gone "$s" || { kill "$s"; fail "SIGKILL: rig-sim $s outlived rigscope"; }
for _ in $(seq 600); do [ -e "$tmp/rig-KILL" ] || break; sleep 0.1; done
[ ! -e "$tmp/rig-KILL" ] || fail "SIGKILL: rig-sim ended but left its link"
echo "SIGKILL: rig-sim ended with it"
