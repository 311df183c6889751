#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# rig-sim ends when the program that started it does, even one killed
# outright (no rig left holding a link for nobody), unless --outlive-parent.
# usage: test-parent-exit.sh RIG-SIM FIRMWARE.elf
set -u
sim=$1 fw=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# meson defines this test only when it builds both
for part in "$sim" "$fw"; do
  [ -e "$part" ] || fail "$part is not there, though meson built it for this test"
done
gone() {
  st=$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null)
  [ -z "$st" ] || [ "$st" = Z ]
}

# a parent (a shell) starts rig-sim and is killed with SIGKILL
run() { # LINK [rig-sim options]: sets p (the parent) and s (rig-sim)
  link=$1
  shift
  sh -c '"$@" & echo $! >"'"$tmp"'/pid"; wait' sh "$sim" --firmware "$fw" --link "$link" --quiet "$@" &
  p=$!
  for _ in $(seq 600); do [ -s "$tmp/pid" ] && [ -e "$link" ] && break; sleep 0.1; done # polled
  s=$(cat "$tmp/pid")
  rm -f "$tmp/pid"
  [ -n "$s" ] && [ -e "$link" ] || fail "rig-sim did not start"
}

run "$tmp/rig0"
kill -9 "$p"
wait "$p" 2>/dev/null
for _ in $(seq 600); do gone "$s" && break; sleep 0.1; done # polled, 60 s at most
gone "$s" || { kill "$s"; fail "rig-sim $s outlived its parent"; }
for _ in $(seq 600); do [ -e "$tmp/rig0" ] || break; sleep 0.1; done
[ ! -e "$tmp/rig0" ] || fail "rig-sim left its link behind"
echo "parent killed: rig-sim stopped and removed its link"

run "$tmp/rig1" --outlive-parent
kill -9 "$p"
wait "$p" 2>/dev/null
sleep 1 # not a wait for something: a second in which it must not end
gone "$s" && fail "rig-sim --outlive-parent ended with its parent"
kill "$s"
for _ in $(seq 600); do gone "$s" && break; sleep 0.1; done
gone "$s" || { kill -9 "$s"; fail "rig-sim did not stop on SIGTERM"; }
echo "--outlive-parent: kept running until told to stop"
