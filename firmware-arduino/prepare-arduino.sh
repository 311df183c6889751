#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Copy the protocol library into the sketch (src/proto/), where the Arduino
# IDE compiles it. Run again after proto/ changes.
# usage: sh prepare-arduino.sh [PROTO_DIR]   (default: ../proto next to this folder)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
proto=${1:-$here/../proto}
[ -f "$proto/rs_proto.h" ] || { echo "prepare-arduino: no rs_proto.h in $proto" >&2; exit 1; }
mkdir -p "$here/src/proto"
rm -f "$here/src/proto/"*.c "$here/src/proto/"*.h
cp "$proto/"*.c "$proto/"*.h "$here/src/proto/"
echo "prepare-arduino: copied $(ls "$here/src/proto" | wc -l) files from $proto to $here/src/proto"
