#!/usr/bin/env bash
# flexnav demo as the README runs it: with no DISPLAY it must start an X server of its own,
# simulate, calibrate from a session streamed through the device, register cradle and patient in
# the tracker's frame, stream the procedure through the device with its tracked base, and write
# the report, the summary, the figures, the video (decoded by video_probe, with FFmpeg's libraries)
# and non-trivial pictures of the requested size.
set -uo pipefail
flexnav="$1" video_probe="$2"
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
rms=$(sed -n 's/^replay: \([0-9.]*\) mm rms from the truth.*/\1/p' "$work/log.txt")
check "the shape is within 15 mm rms of the truth (was $rms)" $py -c "import sys; sys.exit(0 if float('$rms') < 15 else 1)"
check "the procedure went through the device: every frame received, none lost, the base tracked" \
  json_ok "$work/demo/report.json" "j['device']['frames_received'] == j['device']['frames_sent'] == 6001 and
  j['device']['frames_lost'] == 0 and j['device']['base_poses'] > 2900"
check "report.json: the live and replayed shapes against the truth (replay rms < 3 mm, live < 5 mm), the pictures" \
  json_ok "$work/demo/report.json" "j['shape_replay']['rms_mm'] < 3 and j['shape_live']['rms_mm'] < 5 and
  j['shape_replay']['times'] > 100 and len(j['files']['pictures']) == 2"
# At 60 s the gyroscopes stay within their range: the replayed shapes are trusted by their own
# estimate, and the live ones are doubted only while the demo's loop grows and relaxes (32 of 115
# measured; `demo --seconds 20`, below, is too fast for the gyroscopes and says so loudly).
check "report.json: the replayed shapes trusted (at most 1 in 20 not), the live ones doubted for the loop alone" \
  json_ok "$work/demo/report.json" "print(j['trust_live'], j['trust_replay']) or (
  [r := j['trust_replay'], l := j['trust_live']] and r['shapes'] > 100 and r['untrusted'] * 20 <= r['shapes'] and
  l['shapes'] > 100 and l['untrusted'] * 2 < l['shapes'] and l['doubts'] in ('', \"a loop forming (the live tip's lumen is moving)\"))"
check "summary.txt: the replayed shapes' trust" grep -q "^replay: \(all [0-9]* shapes trusted\|[0-9]* of [0-9]* shapes NOT TO BE TRUSTED\)" "$work/demo/summary.txt"
check "the recording is there" test -s "$work/demo/procedure.fnrec"
check "the calibration went through the device and undoes the sensors' errors (worst sensor, against the truth)" \
  json_ok "$work/demo/report.json" "(c := j['calibration'])['frames_recorded'] == c['frames_sent'] == 6001 and c['sensors'] == 32 and
  c['accel_magnitude_error_pct']['max'] < 0.2 and c['accel_magnitude_error_uncalibrated_pct']['max'] > 1 and
  c['mag_magnitude_error_pct']['max'] < 0.5 and c['mag_magnitude_error_uncalibrated_pct']['max'] > 20 and
  c['gyro_bias_error_dps']['max'] < 0.05 and c['gyro_bias_uncalibrated_dps']['max'] > 1"
check "the registrations: 6 cradle markers seen, 6 skin fiducials; true TREs within 2 mm, the composed one within 3 mm" \
  json_ok "$work/demo/report.json" "(r := j['registration'])['cradle_to_tracker']['fiducials'] == 6 and
  r['model_to_tracker']['fiducials'] == 6 and r['cradle_to_tracker']['true_tre_rms_mm'] < 2 and
  r['model_to_tracker']['true_tre_rms_mm'] < 2 and r['instrument_to_model']['true_tre_max_mm'] < 3 and
  0 < r['model_to_tracker']['fre_rms_mm'] < 1"
check "the shape in the model through the registration is within 2 mm rms of the shape alone" \
  json_ok "$work/demo/report.json" "j['shape_replay_in_model']['rms_mm'] < j['shape_replay']['rms_mm'] + 2 and
  j['shape_replay']['tangent_rms_deg'] < 3 and j['plan']['times'] > 100"
check "the loop that forms (the default: from 20 s of 60) is reported once, within 6 s of its start, the tip's lag within 5 mm" \
  json_ok "$work/demo/report.json" "len(j['loops_forming']) == 1 and (l := j['loops_forming'][0])['true_start_s'] == 20 and
  0 < l['reported_s'] - l['true_start_s'] < 6 and abs(l['tip_lag_mm'] - l['true_tip_lag_mm']) < 5"
check "and followed while held: the largest lag within 5 mm of the truth's (~44 mm), the lag's error under 3.5 mm rms (3.1 measured)" \
  json_ok "$work/demo/report.json" "(l := j['loops_forming'][0])['held_until_s'] > 50 and
  abs(l['largest_lag_mm'] - l['true_largest_lag_mm']) < 5 and l['true_largest_lag_mm'] > 30 and l['lag_error_rms_mm'] < 3.5"
for f in fig2_calibration fig3_signals; do
  check "$f.png is a non-trivial PNG" test "$(stat -c %s "$work/demo/$f.png")" -gt 30000
done
"$video_probe" "$work/demo/replay.mp4" > "$work/video.json"
check "the replay video: H.264 4:2:0 at 640x480, its index before its data: $(cat "$work/video.json")" \
  json_ok "$work/video.json" "(j['codec'], j['pixel_format'], j['width'], j['height'], j['index_first']) == ('h264', 'yuv420p', 640, 480, True)"
check "and a frame for every replayed shape, at 8 fps (4x real time), named in report.json" \
  json_ok "$work/demo/report.json" "[v := json.load(open('$work/video.json'))] and v['frames'] == j['trust_replay']['shapes'] > 100 and
  abs(v['duration_s'] - v['frames'] / 8) < 1e-3 and j['files']['video'] == '$work/demo/replay.mp4'"
for f in InstrumentToTracker ModelToTracker TrackerToModel InstrumentToModel; do
  check "registration/$f.json is there" test -s "$work/demo/registration/$f.json"
done
check "the tip's view of each key frame" test "$(stat -c %s "$work/demo/tip_view_001.png")" -gt 20000
check "the ParaView state opens the recording with the plugin's reader" grep -q "FlexNavRecordingReader" "$work/demo/scene.pvsm"
check "and its picture is there" test "$(stat -c %s "$work/demo/paraview.png")" -gt 20000
check "its view is in a layout (the GUI shows it, tests/plugin/gui_state_test.sh)" \
  grep -q '<ProxyCollection name="layouts">' "$work/demo/scene.pvsm"
check "the state draws the colon as the loop left it (colon_at_end.stl)" \
  grep -q "colon_at_end.stl" "$work/demo/scene.pvsm"
check "the summary has every step's figures" grep -q "registration patient (stylus): 6 fiducials" "$work/demo/summary.txt"
check "the stereo images give the same cradle points again through flexnav triangulate" \
  "$flexnav" triangulate --stereo "$work/demo/registration/stereo.json" --left "$work/demo/registration/stereo_left.png" \
    --right "$work/demo/registration/stereo_right.png" --markers aruco --out "$work/seen.csv"
check "and flexnav register gives the cradle's registration from them" \
  "$flexnav" register --fixed "$work/seen.csv" --moving "$work/demo/registration/cradle_fiducials_instrument.csv" --out "$work/T.json"
# The issue's case (issue 29): 20 s pushes the distal gyroscopes past their 500 dps from 4 s. The
# demo says loudly that its shapes are not to be trusted, and counts them (26 s at --speed 5). The
# live path keeps the newest shape when it falls behind, so on a loaded machine it makes fewer
# than the replay's 35.
env -u DISPLAY "$flexnav" demo --seconds 20 --speed 5 --frames 1 --width 320 --height 240 --no-video --out "$work/fast" \
  > "$work/fast.log" 2> "$work/fast.err"
check "demo --seconds 20: a loud line for the live and the replayed shapes" test "$(grep -c \
  "^demo: THE \(LIVE\|REPLAYED\) SHAPES ARE NOT TO BE TRUSTED; warning: [0-9]* of [0-9]* shapes are not to be trusted (from 4.0 s; .*): a gyroscope at its range's end" \
  "$work/fast.err")" -eq 2
check "demo --seconds 20: report.json counts most of the shapes (35 replayed, 25-35 live) as not to be trusted, why, from 4 s" \
  json_ok "$work/fast/report.json" "j['trust_replay']['shapes'] == 35 and 25 <= j['trust_live']['shapes'] <= 35 and
  all(t['untrusted'] >= 0.85 * t['shapes'] and t['first_untrusted_s'] == 4.0 and
  t['doubts'].startswith(\"a gyroscope at its range's end\") for t in (j['trust_live'], j['trust_replay']))"
check "demo --seconds 20: summary.txt too" grep -q "^replay: [0-9]* of 35 shapes NOT TO BE TRUSTED" "$work/fast/summary.txt"
finish demo
