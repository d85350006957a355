#!/usr/bin/env bash
# The device stream as a user runs it: a virtual microcontroller on a pseudo-terminal
# (simulate --stream pty), record, info, replay --export-csv; injected CRC failures and lost
# frames counted exactly; the text line mode (--text) the same way, recorded as the same frames;
# a recorder killed with -9 leaves a recording that still opens; a reconnect across a device
# restart; a recording replayed as a device (replay:) and copied; a device whose frames lie; bad inputs (one stderr line, non-zero exit, nothing written).
set -uo pipefail
flexnav="$1"
source_dir="$2"
source "$(dirname "$0")/check_lib.sh"

for sub in record info replay; do check "$sub --help" "$flexnav" "$sub" --help > /dev/null; done

# start_device NAME ARGS...: the virtual device in the background; sets $device and $device_pid.
start_device() {
  local name="$1"; shift
  "$flexnav" simulate --stream pty "$@" > "$work/$name.out" 2> "$work/$name.err" &
  device_pid=$!
  for _ in $(seq 200); do [ -s "$work/$name.out" ] && break; sleep 0.05; done
  device=$(head -1 "$work/$name.out")
}
sent() {  # sent NAME KEY: a count from the device's final JSON line on stderr
  $py -c "import json; print(json.loads(open('$work/$1.err').read().strip().splitlines()[-1])['$2'])"
}
# stream NAME SIMULATE_ARGS...: one device, one recording $work/NAME.rec, its info $work/NAME.json;
# record reads with --format $format (default auto).
stream() {
  local name="$1"; shift
  start_device "$name" --sensors 32 --rate 200 --seconds 3 "$@"
  "$flexnav" record --device "$device" --out "$work/$name.rec" --format "${format:-auto}" > "$work/$name.record.json" 2> "$work/$name.record.err"
  check "$name: record exits 0" test $? -eq 0
  wait "$device_pid"
  check "$name: simulate exits 0" test $? -eq 0
  check "$name: one JSON line on stderr" test "$(wc -l < "$work/$name.err")" -eq 1
  "$flexnav" info "$work/$name.rec" > "$work/$name.json"
  check "$name: info exits 0" test $? -eq 0
}

# A clean stream: every frame sent arrives, none lost.
stream clean
check "clean: 600 frames sent, all taken by the pty" test "$(sent clean frames_sent)" -eq 600 -a "$(sent clean frames_unsent)" -eq 0
check "clean: frames == frames_sent, 0 lost" json_ok "$work/clean.json" \
  "j['frames'] == 600 and j['crc_errors'] == 0 and j['dropped_frames'] == 0 and j['resyncs'] == 0"
check "clean: sensors, rate, duration" json_ok "$work/clean.json" \
  "j['sensors'] == 32 and abs(j['rate_hz'] - 200) < 1e-6 and abs(j['duration_s'] - 3) < 1e-6 and not j['truncated_tail']"
"$flexnav" replay "$work/clean.rec" --export-csv "$work/clean.csv" > /dev/null
check "replay: rows == frames x sensors" test "$(grep -vc '^#' "$work/clean.csv")" -eq $((600 * 32 + 1))
check "replay: the IMU chain header" grep -qx "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz" "$work/clean.csv"
check "replay: says raw counts without an instrument" grep -q "^# raw int16 counts" "$work/clean.csv"
check "replay: t from the first frame, last at 2.995 s" test "$(tail -1 "$work/clean.csv" | cut -d, -f1,2)" = "2.995000,31"
# An output that is the run's own input is refused, and the input is left as it was.
cp "$work/clean.rec" "$work/same.rec"
expect_error "replay over its own recording" "is also this run's input" replay "$work/same.rec" --export-csv "$work/./same.rec"
check "the recording is untouched" cmp -s "$work/clean.rec" "$work/same.rec"
expect_error "record over an existing file" "exists: give --replace to write over it" record --device "replay:$work/clean.rec?speed=0" --out "$work/same.rec"
expect_error "record over the recording it replays" "is also this run's input" record --device "replay:$work/same.rec?speed=0" --out "$work/same.rec" --replace
# --replace with a device that gives no frame: the old file stays, whole.
"$flexnav" record --device /dev/null --out "$work/same.rec" --replace > /dev/null 2>&1
check "record --replace without a frame leaves the old recording" cmp -s "$work/clean.rec" "$work/same.rec"
"$flexnav" record --device "replay:$work/clean.rec?speed=0" --out "$work/copy.rec" > /dev/null 2>&1
"$flexnav" record --device "replay:$work/clean.rec?speed=0" --out "$work/copy.rec" --replace > /dev/null 2>&1
check "record --replace writes over it once it has frames" test "$("$flexnav" info "$work/copy.rec" | $py -c 'import json,sys; print(json.load(sys.stdin)["frames"])')" = 600
check "the recording is still untouched" cmp -s "$work/clean.rec" "$work/same.rec"

# Corrupted frames: each one a CRC error, the rest intact (and a sequence gap each).
stream corrupt --corrupt-rate 0.01 --seed 5
corrupted=$(sent corrupt frames_corrupted)
check "corrupt: some frames corrupted ($corrupted)" test "$corrupted" -gt 0
check "corrupt: crc_errors == frames_corrupted, frames == sent - corrupted" json_ok "$work/corrupt.json" \
  "j['crc_errors'] == $corrupted and j['frames'] == $(sent corrupt frames_sent) - $corrupted and j['dropped_frames'] == $corrupted"

# Dropped frames: sequence gaps, counted as dropped_frames.
stream drop --drop-rate 0.02 --seed 7
dropped=$(sent drop frames_dropped)
check "drop: some frames dropped ($dropped)" test "$dropped" -gt 0
check "drop: dropped_frames == frames_dropped, frames == frames_sent" json_ok "$work/drop.json" \
  "j['dropped_frames'] == $dropped and j['frames'] == $(sent drop frames_sent) and j['crc_errors'] == 0"

# Text lines (simulate --text), found out by record's default --format auto: every line sent is a
# frame, stored as the binary frame it encodes, so replay gives the binary stream's CSV exactly.
stream lines --text
check "lines: 600 lines sent, all taken by the pty" test "$(sent lines frames_sent)" -eq 600 -a "$(sent lines frames_unsent)" -eq 0
check "lines: record settled on text" json_ok "$work/lines.record.json" "j['format'] == 'text' and j['frames'] == 600"
check "lines: frames == frames_sent, 0 lost, wire_format text" json_ok "$work/lines.json" \
  "j['frames'] == 600 and j['crc_errors'] == 0 and j['dropped_frames'] == 0 and j['resyncs'] == 0 and j['wire_format'] == 'text'"
check "lines: sensors, rate, duration" json_ok "$work/lines.json" \
  "j['sensors'] == 32 and abs(j['rate_hz'] - 200) < 1e-6 and abs(j['duration_s'] - 3) < 1e-6"
check "clean: wire_format binary" json_ok "$work/clean.json" "j['wire_format'] == 'binary'"
"$flexnav" replay "$work/lines.rec" --export-csv "$work/lines.csv" > /dev/null
check "lines: replay gives the binary stream's rows, byte for byte" \
  cmp -s <(grep -v '^#' "$work/clean.csv") <(grep -v '^#' "$work/lines.csv")

# Corrupted lines, read with --format text: each one a checksum error, the rest intact.
format=text stream textcorrupt --text --corrupt-rate 0.05 --seed 5
corrupted=$(sent textcorrupt frames_corrupted)
check "textcorrupt: some lines corrupted ($corrupted of $(sent textcorrupt frames_sent) sent)" test "$corrupted" -gt 0
check "textcorrupt: crc_errors == frames_corrupted, frames == sent - corrupted" json_ok "$work/textcorrupt.json" \
  "j['crc_errors'] == $corrupted and j['frames'] == $(sent textcorrupt frames_sent) - $corrupted and j['dropped_frames'] == $corrupted and j['malformed_lines'] == 0"

# With the instrument: physical units, 1 g on the accelerometer of a still-ish sensor.
start_device units --sensors 32 --rate 100 --seconds 1
"$flexnav" record --device "$device" --out "$work/units.rec" \
  --instrument "$source_dir/resources/instruments/demo_colonoscope.json" > /dev/null 2>&1
wait "$device_pid"
"$flexnav" replay "$work/units.rec" --export-csv "$work/units.csv" > /dev/null
check "units: says physical units" grep -q "^# physical units" "$work/units.csv"
check "units: |accel| within 5 % of g (bias up to 25 mg per axis)" $py -c "
import csv
rows = [r for r in csv.DictReader(l for l in open('$work/units.csv') if not l.startswith('#'))]
norms = [sum(float(r[k])**2 for k in ('ax','ay','az'))**0.5 for r in rows]
raise SystemExit(0 if len(rows) == 100 * 32 and all(abs(n - 9.80665) < 0.5 for n in norms) else 1)"
check "units: info has_instrument" json_ok <("$flexnav" info "$work/units.rec") "j['has_instrument'] and not j['has_calibration']"

# kill -9 mid-recording: the file opens, with the frames stored before the kill.
start_device killed --sensors 32 --rate 200 --seconds 4
"$flexnav" record --device "$device" --out "$work/killed.rec" > /dev/null 2>&1 &
record_pid=$!
sleep 1.5
kill -9 "$record_pid"
wait "$record_pid" 2> /dev/null
wait "$device_pid"
"$flexnav" info "$work/killed.rec" > "$work/killed.json"
check "killed: info still opens it" test $? -eq 0
check "killed: about 1.5 s of frames kept" json_ok "$work/killed.json" "100 < j['frames'] < 500 and j['sensors'] == 32"

# A cut inside the last frame record: a truncated tail, reported, not an error.
last_frame_end=$($py -c "
import struct
b = open('$work/clean.rec', 'rb').read()
at = 16 + struct.unpack_from('<I', b, 12)[0] + 4  # past the header (docs/recording.md)
end = at
while at < len(b):
    kind, length = b[at], struct.unpack_from('<I', b, at + 4)[0]
    at += 8 + length + 4
    if kind == 1: end = at
print(end)")
head -c $((last_frame_end - 7)) "$work/clean.rec" > "$work/cut.rec"
"$flexnav" info "$work/cut.rec" > "$work/cut.json"
check "cut: info exits 0" test $? -eq 0
check "cut: 599 frames, truncated_tail" json_ok "$work/cut.json" "j['frames'] == 599 and j['truncated_tail'] and j['tail'] == 'truncated'"
"$flexnav" replay "$work/cut.rec" --export-csv "$work/cut.csv" > /dev/null
check "cut: replays the whole records" test "$(grep -vc '^#' "$work/cut.csv")" -eq $((599 * 32 + 1))

# One flipped bit in the 12th frame record once ended replay silently at 8 % of the frames: the
# record is skipped, the damage reported, and replay refuses unless --accept-damage.
$py -c "
import struct
b = bytearray(open('$work/clean.rec', 'rb').read())
at = 16 + struct.unpack_from('<I', b, 12)[0] + 4
frames = 0
while True:
    kind, length = b[at], struct.unpack_from('<I', b, at + 4)[0]
    if kind == 1:
        frames += 1
        if frames == 12: break
    at += 8 + length + 4
b[at + 40] ^= 0x10
open('$work/flipped.rec', 'wb').write(b)"
"$flexnav" info "$work/flipped.rec" > "$work/flipped.json"
check "flipped bit: info exits 0" test $? -eq 0
check "flipped bit: 599 frames, one damaged span, a complete tail" json_ok "$work/flipped.json" \
  "j['frames'] == 599 and j['damaged_spans'] == 1 and j['damaged_bytes'] > 0 and j['tail'] == 'complete' and j['dropped_frames'] == 1"
echo "an existing export" > "$work/flipped.csv"
expect_error "flipped bit: replay refuses a damaged recording" "1 damaged span (.* bytes from byte .*) skipped; --accept-damage" \
  replay "$work/flipped.rec" --export-csv "$work/flipped.csv"
check "flipped bit: the existing export is untouched" grep -qx "an existing export" "$work/flipped.csv"
"$flexnav" replay "$work/flipped.rec" --export-csv "$work/flipped.csv" --accept-damage > /dev/null
check "flipped bit: --accept-damage exports the 599 sound frames" test "$(grep -vc '^#' "$work/flipped.csv")" -eq $((599 * 32 + 1))
check "flipped bit: the CSV says the damage" grep -q "^# damaged recording: 1 damaged span" "$work/flipped.csv"

# Reconnect: the device goes away and comes back under the same name (--link).
start_device first --sensors 8 --rate 100 --seconds 1.5 --link "$work/ttyFLEX"
first_pid=$device_pid
# record's own limit leaves room for a loaded machine: the two runs, the pause, two starts of the
# device and record's back-off between its tries take about 4.5 s on a quiet one.
"$flexnav" record --device "$work/ttyFLEX" --out "$work/re.rec" --reconnect --seconds 12 > "$work/re.record.json" 2> "$work/re.record.err" &
record_pid=$!
wait "$first_pid"
sleep 0.5
start_device second --sensors 8 --rate 100 --seconds 1.5 --link "$work/ttyFLEX" --seed 2
wait "$device_pid"
wait "$record_pid"
check "reconnect: record exits 0" test $? -eq 0
check "reconnect: reopened the device" json_ok "$work/re.record.json" "j['reconnects'] >= 1"
"$flexnav" info "$work/re.rec" > "$work/re.json"
echo "reconnect: sent $(sent first frames_sent) + $(sent second frames_sent); recorded $(cat "$work/re.json")"
check "reconnect: frames of both runs, none lost" json_ok "$work/re.json" \
  "j['frames'] == $(sent first frames_sent) + $(sent second frames_sent) and j['dropped_frames'] == 0 and j['out_of_order'] == 0 and j['segments'] == 2"
check "reconnect: the link is gone" test ! -e "$work/ttyFLEX"

# A recording replayed as a device (replay:FILE[?speed=S]): copied through the whole live path,
# the same frames; as fast as possible (speed=0) and as recorded (the default, speed 1).
sample="$source_dir/resources/recordings/virtual_colonoscope_1.5s.fnrec"
"$flexnav" record --device "replay:$sample?speed=0" --out "$work/copy.fnrec" \
  --instrument "$source_dir/resources/instruments/demo_colonoscope.json" > "$work/copy.record.json" 2> "$work/copy.record.err"
check "replay copy: record exits 0" test $? -eq 0
check "replay copy: 150 frames, none lost, the device ended" json_ok "$work/copy.record.json" \
  "j['frames'] == 150 and j['crc_errors'] == 0 and j['dropped_frames'] == 0 and j['device_ended'] and j['format'] == 'binary'"
"$flexnav" info "$work/copy.fnrec" > "$work/copy.json"
check "replay copy: info exits 0" test $? -eq 0
"$flexnav" info "$sample" > "$work/sample.json"
check "replay copy: info frames 150, the sample's sensors, rate and duration" json_ok "$work/copy.json" "
j['frames'] == 150 and j['dropped_frames'] == 0 and not j['truncated_tail'] and
all(j[k] == json.load(open('$work/sample.json'))[k] for k in ('frames', 'sensors', 'rate_hz', 'duration_s'))"
"$flexnav" replay "$sample" --export-csv "$work/sample.csv" > /dev/null
"$flexnav" replay "$work/copy.fnrec" --export-csv "$work/copy.csv" > /dev/null
check "replay copy: the same samples, row for row (the sample's instrument given again)" cmp -s <(grep -v '^#' "$work/sample.csv") <(grep -v '^#' "$work/copy.csv")
check "replay copy: speed 0 well under the recording's 1.5 s" json_ok "$work/copy.record.json" "j['elapsed_s'] < 0.75"
"$flexnav" record --device "replay:$sample" --out "$work/copy1.fnrec" > "$work/copy1.record.json" 2> /dev/null
check "replay copy: speed 1 takes about the recording's 1.49 s" json_ok "$work/copy1.record.json" \
  "j['frames'] == 150 and j['elapsed_s'] >= 0.9 * 1.49"

# A device whose frames lie (tests/ui/lying_device.py): 64, 1 and 33 sensors among 32, a sequence
# that jumps 11 times, a frame stamped a second back. The recording refuses the first four and
# counts every lie; info's duration stays the 2 s it streamed; the CSV's times increase.
$py "$(dirname "$0")/lying_device.py" --lies --seconds 2 > "$work/liar.out" &
liar_pid=$!
for _ in $(seq 100); do [ -s "$work/liar.out" ] && break; sleep 0.05; done
"$flexnav" record --device "tcp://127.0.0.1:$(awk '/^port/ {print $2}' "$work/liar.out")" --out "$work/liar.fnrec" \
  --instrument "$source_dir/resources/instruments/demo_colonoscope.json" > "$work/liar.record.json"
wait "$liar_pid"
echo "record: $(cat "$work/liar.record.json")"
check "lying device: record refuses 3 frames of another sensor count and 1 stamped back, counts 11 sequence jumps" \
  json_ok "$work/liar.record.json" "j['frames'] == 396 and j['wrong_sensors'] == 3 and j['time_backwards'] == 1 and
  j['sequence_jumps'] == 11 and j['dropped_frames'] == 4 and j['time_leaps'] == 0"
"$flexnav" info "$work/liar.fnrec" > "$work/liar.json"
check "lying device: info says 2 s at 200 Hz, 32 sensors, and every lie" json_ok "$work/liar.json" \
  "j['frames'] == 396 and j['sensors'] == 32 and abs(j['duration_s'] - 2.0) < 1e-6 and abs(j['rate_hz'] - 200) < 1e-6 and
  j['wrong_sensors'] == 3 and j['time_backwards'] == 1 and j['sequence_jumps'] == 11 and j['segments'] == 1"
"$flexnav" replay "$work/liar.fnrec" --export-csv "$work/liar.csv" > /dev/null
check "lying device: the CSV's 396 frames, their times increasing" $py -c "
import sys
t = [float(l.split(',')[0]) for l in open('$work/liar.csv') if l[0].isdigit() and l.split(',')[1] == '0']
sys.exit(0 if len(t) == 396 and all(b > a for a, b in zip(t, t[1:])) else 1)"

# Bad inputs: one line, non-zero, nothing written.
printf 'not a recording, just text\n' > "$work/text.rec"
head -c 20 "$work/clean.rec" > "$work/short_header.rec"
printf '{"name": "x"' > "$work/bad_instrument.json"
expect_error "missing device" "No such file" record --device "$work/no-such-tty" --out "$work/bad1.rec"
expect_error "unknown scheme" "unknown scheme" record --device "udp://127.0.0.1:9" --out "$work/bad2.rec"
expect_error "bad baud rate" "baud" record --device "/dev/null?baud=300x" --out "$work/bad3.rec"
expect_error "nobody listening" "cannot connect" record --device "tcp://127.0.0.1:1" --out "$work/bad4.rec"
expect_error "device without frames" "no intact frame" record --device /dev/null --out "$work/bad5.rec"
expect_error "bad instrument" "bad_instrument.json" record --device /dev/null --out "$work/bad6.rec" --instrument "$work/bad_instrument.json"
expect_error "reconnect without seconds" "needs --seconds" record --device /dev/null --out "$work/bad7.rec" --reconnect
expect_error "bad recording file" "not a FlexNav recording" info "$work/text.rec"
expect_error "truncated header" "truncated recording header" info "$work/short_header.rec"
expect_error "missing recording" "cannot open" info "$work/none.rec"
expect_error "replay of a bad recording" "truncated recording header" replay "$work/short_header.rec" --export-csv "$work/bad8.csv"
expect_error "unknown transport" "stream" simulate --stream serial --seconds 1
expect_error "too many sensors" "sensors" simulate --stream pty --sensors 65 --seconds 1
expect_error "rates above 1" "must not exceed 1" simulate --stream pty --corrupt-rate 0.7 --drop-rate 0.5 --seconds 1
start_device mismatch --text --sensors 4 --rate 100 --seconds 0.5
expect_error "binary reader on a text device" "no intact frame" record --device "$device" --format binary --out "$work/bad9.rec"
wait "$device_pid"
start_device other --sensors 8 --rate 100 --seconds 0.5
expect_error "record: a device of another chain than --instrument's" "no frame with the instrument's 32 sensors arrived" \
  record --device "$device" --instrument "$source_dir/resources/instruments/demo_colonoscope.json" --out "$work/bad16.rec"
wait "$device_pid"
expect_error "replay of a missing recording" "cannot open recording" record --device "replay:$work/none.fnrec" --out "$work/bad11.rec"
expect_error "replay of a file that is not a recording" "not a FlexNav recording" record --device "replay:$work/text.rec?speed=0" --out "$work/bad12.rec"
expect_error "replay at a bad speed" "bad speed" record --device "replay:$sample?speed=-2" --out "$work/bad13.rec"
expect_error "unknown wire format" "format" record --device /dev/null --format ascii --out "$work/bad10.rec"
# The registration stored with the recording (record --transform): info says so.
echo '{"name": "InstrumentToModel", "matrix": [[1, 0, 0, 100], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}' > "$work/I2M.json"
"$flexnav" record --device "replay:$sample?speed=0" --transform "$work/I2M.json" --out "$work/placed.fnrec" > /dev/null 2>&1
check "record --transform: stored, info says so" json_ok <("$flexnav" info "$work/placed.fnrec") "j['has_instrument_to_model'] and j['frames'] == 150"
check "no --transform: none stored" json_ok <("$flexnav" info "$sample") "not j['has_instrument_to_model']"
echo '{}' > "$work/not_a_transform.json"
expect_error "record --transform with a file that is no transform" "field 'matrix' is missing" \
  record --device "replay:$sample?speed=0" --transform "$work/not_a_transform.json" --out "$work/bad15.rec"
mkdir -p "$work/a_folder.fnrec"
expect_error "a directory as a recording" "a_folder.fnrec: is a directory, not a recording" info "$work/a_folder.fnrec"
echo '{}' > "$work/empty_calibration.json"
expect_error "any JSON as a calibration" "empty_calibration.json: not a chain calibration (flexnav calibrate --chain): field 'sensors' is missing" \
  record --device "replay:$sample?speed=0" --calibration "$work/empty_calibration.json" --out "$work/bad14.rec"
check "bad runs wrote nothing" test -z "$(find "$work" -name 'bad*' ! -name 'bad_instrument.json')"
check "no temporary files left" test -z "$(find "$work" -name '*.tmp.*')"

finish stream
