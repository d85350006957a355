#!/usr/bin/env bash
# flexnav demo as the README runs it: with no DISPLAY it must re-run itself under xvfb-run,
# simulate, stream the procedure through the device with its tracked base, and write the
# report and non-trivial pictures of the requested size.
set -uo pipefail
flexnav="$1"
source "$(dirname "$0")/check_lib.sh"
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8}'; }

# 60 s: faster insertions turn the shaft faster than the gyros' 500 deg/s range.
env -u DISPLAY "$flexnav" demo --seconds 60 --frames 2 --width 640 --height 480 --out "$work/demo" > "$work/log.txt" 2>&1
rc=$?
cat "$work/log.txt"
check "demo exits 0" test $rc -eq 0
check "demo prints where the pictures are" grep -q "picture: $work/demo/frame_001.png" "$work/log.txt"
for f in frame_000 frame_001; do
  check "$f.png is a PNG" test "$(head -c 8 "$work/demo/$f.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a"
  check "$f.png is 640x480" test "$(png_size "$work/demo/$f.png")" = "640x480"
  check "$f.png is not trivial (> 30 kB)" test "$(stat -c %s "$work/demo/$f.png")" -gt 30000
done
check "the instrument moved between frames" test "$(md5sum < "$work/demo/frame_000.png")" != "$(md5sum < "$work/demo/frame_001.png")"
check "the simulation is there too" test -s "$work/demo/sim/imu.csv"
check "the reconstructed shape is there" test -s "$work/demo/shape.csv"
rms=$(sed -n 's/^shape: .*, \([0-9.]*\) mm rms from the truth.*/\1/p' "$work/log.txt")
check "the shape is within 15 mm rms of the truth (was $rms)" $py -c "import sys; sys.exit(0 if float('$rms') < 15 else 1)"
check "the procedure went through the device: every frame received, none lost, the base tracked" \
  json_ok "$work/demo/report.json" "j['device']['frames_received'] == j['device']['frames_sent'] == 6001 and
  j['device']['frames_lost'] == 0 and j['device']['base_poses'] > 2900"
check "report.json: the live and replayed shapes against the truth (replay rms < 3 mm, live < 5 mm), the pictures" \
  json_ok "$work/demo/report.json" "j['shape_replay']['rms_mm'] < 3 and j['shape_live']['rms_mm'] < 5 and
  j['shape_replay']['times'] > 100 and len(j['files']['pictures']) == 2"
check "the recording is there" test -s "$work/demo/procedure.fnrec"
finish demo
