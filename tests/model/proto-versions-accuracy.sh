#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The estimators' accuracy on the emulated board's truth with the rig
# sending protocol version 1 and version 2, at the same (default) rates:
# the whole chain of e2e-rig-sim.sh (calibrations from the rig's own still,
# six-face and tumble sessions, then 'model' on tumble and flight with the
# robust filter and the offline estimator) once per firmware, the same
# seeds. Version 2 must not be worse (by more than 0.02 deg RMS on any
# axis: the two firmwares read the sensors at slightly different instants,
# so their noise differs). Then at version 2's nine-axis rates (40 IMU
# blocks and 40 magnetometer samples a second, which version 1 cannot send
# at 9600 bps): version 2's rig itself, and the coding alone - a version 1
# rig at 19200 baud sends the samples exactly, and the same capture
# transcoded to version 2 (coarsened where the caps bind: the flight's
# attitude steps, the carry's footsteps) must not be worse either. Prints
# every figure.
# usage: proto-versions-accuracy.sh RIG_SIM RIGSCOPE_CLI FIRMWARE_V1 FIRMWARE PROTO_TOOL FIRMWARE_V1_19200
set -u
sim=$1 cli=$2 fw1=$3 fw2=$4 tool=$5 fw1fast=$6
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$tool" set-rates 5,8,25,8,0,0,50 >"$d/nine.cmd" || fail "set-rates"

session() { # V NAME SECONDS RIG-SIM-OPTIONS...: run, import; the truth in V.NAME.csv
  v=$1 name=$2 secs=$3
  shift 3
  case $v in
  1) fw=$fw1 ;;
  2) fw=$fw2 ;;
  *) fw=$fw1fast ;;
  esac
  "$sim" --firmware "$fw" --speed 0 --duration "$secs" --capture "$d/$v.$name.bin" \
    --truth "$d/$v.$name.csv" --quiet "$@" || fail "rig-sim $v $name"
  "$cli" import --db "$d/$v.db" "$d/$v.$name.bin" >/dev/null || fail "import $v $name"
}

calibrate() { # V
  v=$1 db="$d/$1.db"
  session "$v" still 20 --scenario static
  "$cli" calibrate gyro --db "$db" --session last --output "$d/$v.gyro.json" >/dev/null ||
    fail "gyro calibration $v"
  i=0
  for face in "--roll-deg 0" "--roll-deg 180" "--roll-deg 90" "--roll-deg -90" \
    "--pitch-deg 89" "--pitch-deg -89"; do
    i=$((i + 1))
    # shellcheck disable=SC2086
    session "$v" face$i 8 --scenario static $face
    "$cli" export --db "$db" last --csv "$d/$v.face$i.export" >/dev/null 2>&1 || fail "export face $i"
    if [ $i -eq 1 ]; then head -1 "$d/$v.face1.export" >"$d/$v.faces.csv"; fi
    tail -n +2 "$d/$v.face$i.export" | awk -F, -v off=$((i * 100)) 'BEGIN {OFS = ","} {$1 += off; print}' \
      >>"$d/$v.faces.csv"
  done
  "$cli" calibrate accel --input "$d/$v.faces.csv" --output "$d/$v.accel.json" >/dev/null ||
    fail "accelerometer calibration $v"
  session "$v" tumble 180 --scenario tumble
  "$cli" calibrate mag --db "$db" --session last --output "$d/$v.mag.json" >/dev/null ||
    fail "magnetometer calibration $v"
}

rms() { # V SESSION-NAME FILTER: "roll pitch yaw" RMS against the truth
  v=$1 db="$d/$1.db"
  id=$("$cli" sessions --db "$db" | awk -v f="$v.$2.bin" '$0 ~ f {print $1}')
  "$cli" model --db "$db" --session "$id" --calib "$d/$v.gyro.json" --calib "$d/$v.accel.json" \
    --calib "$d/$v.mag.json" --truth "$d/$v.$2.csv" --truth-shift auto --declination-deg 2 --json \
    --filter "$3" >"$d/report.json" 2>"$d/err" || { cat "$d/err" >&2; fail "model $v $2 $3"; }
  awk '/"vs_truth"/ {t = 1} t && /"roll"/ {a = "r"} t && /"pitch"/ {a = "p"} t && /"yaw"/ {a = "y"}
       t && /"rms_deg"/ {v[a] = $2 + 0; n++}
       END {if (n != 3) exit 1; printf "%.3f %.3f %.3f\n", v["r"], v["p"], v["y"]}' "$d/report.json" ||
    fail "no accuracy in the report of $v $2 $3"
}

for v in 1 2; do
  calibrate $v
  session $v flight 120 --scenario flight
done
session 2 tumble-nine 180 --scenario tumble --uplink-file "$d/nine.cmd" --uplink-at 1
session 2 flight-nine 120 --scenario flight --uplink-file "$d/nine.cmd" --uplink-at 1
# the coding alone: exact samples (version 1 at 19200 baud) and the same
# frames as version 2 codes them, with version 1's calibrations
for f in gyro accel mag; do cp "$d/1.$f.json" "$d/x.$f.json" && cp "$d/1.$f.json" "$d/y.$f.json"; done
for s in tumble:180 flight:120 carry:60; do
  n=${s%:*}
  session x $n-nine "${s#*:}" --scenario $n --air-bps 19200 --uplink-file "$d/nine.cmd" --uplink-at 1
  "$tool" transcode "$d/x.$n-nine.bin" "$d/y.$n-nine.bin" 2 --coarse-ok >"$d/tc" || fail "transcode $n"
  echo "$n at the nine-axis rates transcoded to version 2: $(cat "$d/tc")"
  cp "$d/x.$n-nine.csv" "$d/y.$n-nine.csv"
  "$cli" import --db "$d/y.db" "$d/y.$n-nine.bin" >/dev/null || fail "import transcoded $n"
  "$tool" codes "$d/y.$n-nine.bin" | sed 's/^/  /'
done

bad=0
echo "RMS against the truth, deg (roll pitch yaw), the rig at the default rates:"
for s in tumble flight; do
  for filter in robust offline; do
    a=$(rms 1 $s $filter) b=$(rms 2 $s $filter)
    echo "  $s $filter: version 1 $a, version 2 $b"
    echo "$a $b" | awk '{for (i = 1; i <= 3; i++) if ($(i + 3) > $i + 0.02) exit 1}' || bad=1
  done
done
echo "at 40 IMU blocks and 40 magnetometer samples a second: version 2's rig; the same samples"
echo "exact (version 1 at 19200 baud) and as version 2 codes them (carry: its accelerometer coarsened"
echo "most, the coding alone):"
for s in tumble flight carry; do
  for filter in robust offline; do
    a=$(rms x $s-nine $filter) b=$(rms y $s-nine $filter)
    if [ $s = carry ]; then
      echo "  $s $filter: exact $a, coded $b"
    else
      echo "  $s $filter: version 2 rig $(rms 2 $s-nine $filter); exact $a, coded $b"
    fi
    echo "$a $b" | awk '{for (i = 1; i <= 3; i++) if ($(i + 3) > $i + 0.02) exit 1}' || bad=1
  done
done
for v in 1 2; do
  echo "bytes received, version $v: tumble $(wc -c <"$d/$v.tumble.bin"), flight $(wc -c <"$d/$v.flight.bin")"
done
echo "version 2 at the nine-axis rates: tumble $(wc -c <"$d/2.tumble-nine.bin"), flight $(wc -c <"$d/2.flight-nine.bin")"
[ $bad -eq 0 ] || fail "version 2 is less accurate than version 1"
exit 0
