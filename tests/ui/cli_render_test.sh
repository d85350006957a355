#!/usr/bin/env bash
# flexnav render as a user runs it: the sample recording inside the colon mesh, with the plan and a
# registration transform, from each camera; PNGs of the requested size and count; the videos (the
# MP4 decoded by video_probe, with FFmpeg's libraries); bad inputs.
set -uo pipefail
flexnav="$1" resources="$2" video_probe="$3"
source "$(dirname "$0")/check_lib.sh"
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8}'; }
rec="$resources/recordings/virtual_colonoscope_1.5s.fnrec"
colon="$resources/anatomy/EdinGCA_3D_00090/large_intestine_20k.stl"
plan="$resources/anatomy/EdinGCA_3D_00090/large_intestine_path.json"
# The base at the plan's start, along it, as a registration would place it.
$py "$(dirname "$0")/entry_transform.py" "$plan" "$work/InstrumentToModel.json"
check "render --help" "$flexnav" render --help > /dev/null
env -u DISPLAY "$flexnav" render "$rec" --mesh "$colon" --plan "$plan" --transform "$work/InstrumentToModel.json" \
  --size 640x360 --fps 5 --out "$work/fixed" > "$work/fixed.log" 2>&1
check "render exits 0 (with no display: under its own Xvfb)" test $? -eq 0
# The sample moves from its first frame: shapes from 0.5 s, when it is seen to move, to 1.4 s.
check "5 frames at 5 fps from 0.5 to 1.3 s" test "$(ls "$work/fixed" | grep -c '^frame_[0-9]\{5\}\.png$')" -eq 5
check "the log says so" grep -q "rendered 5 frames" "$work/fixed.log"
check "frames are 640x360" test "$(png_size "$work/fixed/frame_00000.png")" = "640x360"
check "a frame is not trivial (> 20 kB)" test "$(stat -c %s "$work/fixed/frame_00004.png")" -gt 20000
check "the instrument moved between frames" test "$(md5sum < "$work/fixed/frame_00000.png")" != "$(md5sum < "$work/fixed/frame_00004.png")"
for camera in follow tip; do
  env -u DISPLAY "$flexnav" render "$rec" --mesh "$colon" --transform "$work/InstrumentToModel.json" --camera $camera \
    --size 320x240 --fps 5 --seconds 0.5 --out "$work/$camera" > /dev/null 2>&1
  check "camera $camera: 3 frames in the first 0.5 s" test "$(ls "$work/$camera" | wc -l)" -eq 3
done
env -u DISPLAY "$flexnav" render "$rec" --mesh "$colon" --transform "$work/InstrumentToModel.json" --size 320x240 --fps 10 \
  --video "$work/replay.ogv" --out "$work/video_frames" > "$work/video.log" 2>&1
check "video: exits 0, says where" grep -q "video: $work/replay.ogv" "$work/video.log"
check "video: an Ogg stream" test "$(head -c 4 "$work/replay.ogv")" = "OggS"
check "video: not trivial (> 20 kB for 10 frames)" test "$(stat -c %s "$work/replay.ogv")" -gt 20000
check "video: no temporary file left" test -z "$(find "$work" -name 'replay.ogv.tmp.*')"
env -u DISPLAY "$flexnav" render "$rec" --mesh "$colon" --transform "$work/InstrumentToModel.json" --size 320x240 --fps 10 \
  --video "$work/replay.avi" --out "$work/avi_frames" > "$work/avi.log" 2>&1
check "video .avi: exits 0, says where" grep -q "video: $work/replay.avi" "$work/avi.log"
check "video .avi: a RIFF AVI of Motion JPEG" $py -c "import sys; d = open('$work/replay.avi', 'rb').read(); sys.exit(0 if d[:4] == b'RIFF' and d[8:12] == b'AVI ' and b'MJPG' in d[:4096] else 1)"
check "video .avi: no temporary file left" test -z "$(find "$work" -name 'replay.avi.tmp.*')"
# An odd size: H.264 4:2:0 wants even ones, the last row and column go.
env -u DISPLAY "$flexnav" render "$rec" --mesh "$colon" --transform "$work/InstrumentToModel.json" --size 321x241 --fps 10 \
  --video "$work/replay.mp4" --out "$work/mp4_frames" > "$work/mp4.log" 2>&1
check "video .mp4: exits 0, says where" grep -q "video: $work/replay.mp4" "$work/mp4.log"
rendered=$(sed -n 's/^rendered \([0-9]*\) frames.*/\1/p' "$work/mp4.log")
"$video_probe" "$work/replay.mp4" > "$work/mp4.json"
check "video .mp4: H.264 4:2:0, 321x241 cropped to 320x240, the index before the data: $(cat "$work/mp4.json")" \
  json_ok "$work/mp4.json" "(j['codec'], j['pixel_format'], j['width'], j['height'], j['index_first']) == ('h264', 'yuv420p', 320, 240, True)"
check "video .mp4: every rendered frame ($rendered) decodes, over $rendered / 10 fps seconds" \
  json_ok "$work/mp4.json" "j['frames'] == int('$rendered') > 0 and abs(j['duration_s'] - j['frames'] / 10) < 1e-3 and j['fps'] == 10"
check "video .mp4: no temporary file left" test -z "$(find "$work" -name 'replay.mp4.tmp.*')"
expect_error "a video of another kind" "give a .mp4 (H.264), .ogv (Ogg Theora) or .avi (Motion JPEG) name" \
  render "$rec" --video "$work/never.mp5" --out "$work/never"
expect_error "a video where no folder is" "cannot write $work/no_folder/replay.mp4: No such file or directory" \
  render "$rec" --mesh "$colon" --video "$work/no_folder/replay.mp4" --out "$work/never"
check "the tip's view differs from the following one" test "$(md5sum < "$work/tip/frame_00002.png")" != "$(md5sum < "$work/follow/frame_00002.png")"

# From the simulator's files instead of a recording: a 20 s insertion without sensor errors (so no
# calibration is needed), the body outline and the true shape; its last frame against the baseline.
images="$(dirname "$0")/../images"
body="$resources/anatomy/EdinGCA_3D_00090/body.stl"
"$flexnav" simulate --seconds 20 --noise none --seed 3 --out "$work/ins" > /dev/null
imu_args=(--imu "$work/ins/imu.csv" --instrument "$work/ins/instrument.json" --base "$work/ins/base.csv")
env -u DISPLAY "$flexnav" render "${imu_args[@]}" --truth "$work/ins/truth_centreline.csv" --mesh "$colon" --body "$body" \
  --plan "$plan" --fps 1 --size 640x360 --out "$work/imu" > "$work/imu.log" 2>&1
check "imu: exits 0" test $? -eq 0
check "imu: 18 frames at 1 fps after the 3 s cradle start (3 to 20 s)" test "$(ls "$work/imu" | wc -l)" -eq 18
tip_off=$(sed -n 's/^last frame:.* tip \([0-9.]*\) mm off the plan.*/\1/p' "$work/imu.log")
rms=$(sed -n 's/^last frame:.*truth, \([0-9.]*\) mm rms.*/\1/p' "$work/imu.log")
check "imu: the last frame's shape is within 5 mm rms of the truth (was $rms)" $py -c "import sys; sys.exit(0 if 0 < float('$rms') < 5 else 1)"
inserted=$(sed -n 's/^last frame:.* inserted \([0-9.]*\) mm.*/\1/p' "$work/imu.log")
along=$(sed -n 's/^last frame:.* mm off the plan, \([0-9.]*\) mm along.*/\1/p' "$work/imu.log")
check "imu: the caption's insertion depth ($inserted mm) is within 30 mm of how far along the plan the tip is ($along mm)" \
  $py -c "import sys; sys.exit(0 if abs(float('$inserted') - float('$along')) < 30 else 1)"
check "imu: the tip is within 15 mm of the plan at 20 s (was $tip_off)" $py -c "import sys; sys.exit(0 if float('$tip_off') < 15 else 1)"
compare() { pvpython "$images/compare_png.py" "$@" --tolerance 40 --max-share 0.003; }
check "imu: the last frame looks as the baseline does" compare "$images/render_insertion_20s.png" "$work/imu/frame_00017.png"
differs() { ! compare "$@"; }
check "imu: the frame 3 s earlier does not (the comparison can fail)" differs "$images/render_insertion_20s.png" "$work/imu/frame_00014.png"

check "imu: the last frame's shape (20 s) is trusted: its caption has no warning" \
  sh -c "grep '^last frame:' '$work/imu.log' | grep -qv 'NOT TRUSTED'"

# Sensor 3's magnetometer dies at 10 s (it repeats its last reading): render says so as `shape` does.
awk -F, -v OFS=, 'NR > 1 && $2 == 3 && $1 >= 10 { if (!held) { x = $9; y = $10; z = $11; held = 1 } $9 = x; $10 = y; $11 = z } { print }' \
  "$work/ins/imu.csv" > "$work/dead3.csv"
env -u DISPLAY "$flexnav" render --imu "$work/dead3.csv" --instrument "$work/ins/instrument.json" --base "$work/ins/base.csv" \
  --mesh "$colon" --fps 1 --seconds 1 --size 320x240 --out "$work/dead3_frames" > /dev/null 2> "$work/dead3.err"
check "imu: a dead magnetometer gets its warning line: $(grep magnetometer "$work/dead3.err")" \
  grep -q "^warning: sensor 3: magnetometer repeats one reading while the sensor turns (dead?): heading from gyro and accelerometer only for [0-9]* % of the run$" "$work/dead3.err"

# A shape not to be trusted (issue 29): the 20 s insertion of seed 1 pushes the distal gyroscopes
# past their 500 dps from 4 s. The caption says so and why (in amber), render warns once on stderr.
"$flexnav" simulate --seconds 20 --noise none --seed 1 --out "$work/fast" > /dev/null
env -u DISPLAY "$flexnav" render --imu "$work/fast/imu.csv" --instrument "$work/fast/instrument.json" --base "$work/fast/base.csv" \
  --mesh "$colon" --fps 1 --seconds 2 --size 320x240 --out "$work/fast_frames" > "$work/fast.log" 2> "$work/fast.err"
check "untrusted: the last caption (5 s) says NOT TRUSTED, the tip's sigma and why" \
  grep -q "^last frame: FlexNav  t =   5.00 s.* NOT TRUSTED: tip sigma [0-9.]* mm: a gyroscope at its range's end" "$work/fast.log"
check "untrusted: one warning line on stderr, 2 of the 3 shapes from 4 s" \
  grep -qx "warning: 2 of 3 shapes are not to be trusted (from 4.0 s; the tip up to [0-9]* mm off by their own estimate): a gyroscope at its range's end.*" "$work/fast.err"

# A loop forming (simulate --loop-bulge-mm, from 20 s): the caption says so while it is held.
"$flexnav" simulate --seconds 60 --noise none --twist none --seed 3 --loop-bulge-mm 34 --loop-times-s 20 29 45 \
  --out "$work/loop" > /dev/null
env -u DISPLAY "$flexnav" render --imu "$work/loop/imu.csv" --instrument "$work/loop/instrument.json" --base "$work/loop/base.csv" \
  --mesh "$colon" --fps 1 --size 320x240 --seconds 25 --look-ahead-s 0 --out "$work/loop_frames" > "$work/loop.log" 2>&1
lag=$(sed -n 's/^last frame:.*LOOP FORMING since \([0-9.]*\) s: tip lags \([0-9]*\) mm.*/\1 \2/p' "$work/loop.log")
truth_lag=$($py -c "import json; print([s['tip_lag_mm'] for s in json.load(open('$work/loop/truth_loop.json'))['samples'] if abs(s['t'] - 28) < 1e-6][0])")
check "loop: the last frame (28 s) says a loop is forming since about 20 s, the tip lagging as the truth's $truth_lag mm (was: $lag)" \
  $py -c "import sys; b, l = map(float, '$lag'.split()); sys.exit(0 if abs(b - 20) < 2 and abs(l - $truth_lag) < 5 else 1)"

expect_error "a recording and --imu" "give a recording REC or --imu CSV, not both" render "$rec" "${imu_args[@]}" --out "$work/never"
expect_error "neither" "give a recording REC or --imu CSV, not both" render --out "$work/never"
expect_error "--imu without an instrument" "--imu needs --instrument" render --imu "$work/ins/imu.csv" --out "$work/never"
expect_error "--truth with a recording" "--base and --truth go with --imu" render "$rec" --truth "$work/ins/truth_centreline.csv" --out "$work/never"
expect_error "a body that is no mesh" "cannot read mesh" render "$rec" --body "$plan" --out "$work/never"
expect_error "a size too small" "--size must be WIDTHxHEIGHT" render "$rec" --size 10x10 --out "$work/never"
expect_error "an unknown camera" "--camera" render "$rec" --camera sideways --out "$work/never"
expect_error "not a recording" "not a FlexNav recording" render "$colon" --out "$work/never"
expect_error "a plan that is no plan" "no 'points' array" render "$rec" --plan "$work/InstrumentToModel.json" --out "$work/never"
expect_error "a transform that is no transform" "field 'matrix' is missing" render "$rec" --transform "$plan" --out "$work/never"
check "bad runs wrote nothing" test ! -e "$work/never"
finish render
