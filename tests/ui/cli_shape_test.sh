#!/usr/bin/env bash
# flexnav shape as a user runs it: simulate, calibrate the chain, reconstruct with the tracked
# base, compare with the truth; every method; bad inputs.
set -uo pipefail
flexnav="$1"
source "$(dirname "$0")/check_lib.sh"

"$flexnav" simulate --seconds 30 --seed 5 --out "$work/ins" > /dev/null
"$flexnav" simulate --scenario calibration --seconds 40 --seed 5 --out "$work/cal" > /dev/null
"$flexnav" calibrate --chain --input "$work/cal/imu.csv" --out "$work/chain.json" > /dev/null
check "shape --help" "$flexnav" shape --help > /dev/null
"$flexnav" shape --instrument "$work/ins/instrument.json" --imu "$work/ins/imu.csv" --base "$work/ins/base.csv" \
  --calibration "$work/chain.json" --out "$work/shape.csv" --sensors-out "$work/sensors.csv" \
  --loops-out "$work/loops.json" --truth "$work/ins/truth_centreline.csv" --every-ms 500 --summary-out "$work/summary.json" \
  > "$work/report.txt" 2> "$work/report_err.txt"
check "shape exits 0" test $? -eq 0
check "DESIGN columns first" test "$(head -1 "$work/shape.csv" | cut -d, -f1-5)" = "t,arc_mm,x_mm,y_mm,z_mm"
# 3 s to 30 s every 0.5 s = 55 shapes of 161 points (every 10 mm over 1600 mm). A shorter insertion
# pushes the tip 1.3 m in seconds: accelerations no AHRS levels through.
check "55 shapes x 161 points" test "$(tail -n +2 "$work/shape.csv" | wc -l)" -eq $((55 * 161))
check "32 sensor positions per shape" test "$(tail -n +2 "$work/sensors.csv" | wc -l)" -eq $((55 * 32))
check "loops file is a JSON list" json_ok "$work/loops.json" "isinstance(j, list)"
rms=$(sed -n 's/.*: rms \([0-9.]*\) mm.*/\1/p' "$work/report.txt")
check "error against the truth printed and below 5 mm (was $rms)" $py -c "import sys; sys.exit(0 if float('$rms') < 5 else 1)"
check "the report names the look-ahead" grep -q "10 s look-ahead" "$work/report.txt"
check "summary: 55 shapes, every sensor's magnetometer gave its heading" json_ok "$work/summary.json" \
  "j['shapes'] == 55 and [s['sensor'] for s in j['sensors']] == list(range(32)) and all(s['field']['verdict'] == 'ok' for s in j['sensors'])"
check "no field warning" test "$(grep -c magnetometer "$work/report_err.txt")" -eq 0
# Sensor 3's magnetometer dies at 10 s: it repeats its last reading. The summary names it (the
# chain withholds its field as soon as it differs from the rest of the chain's, and a repeat
# through a 10 deg turn is no live field), the other 31 stay ok, and one warning line says so.
awk -F, -v OFS=, 'NR > 1 && $2 == 3 && $1 >= 10 { if (!held) { x = $9; y = $10; z = $11; held = 1 } $9 = x; $10 = y; $11 = z } { print }' \
  "$work/ins/imu.csv" > "$work/dead3.csv"
"$flexnav" shape --instrument "$work/ins/instrument.json" --imu "$work/dead3.csv" --base "$work/ins/base.csv" \
  --calibration "$work/chain.json" --out "$work/shape_dead3.csv" --every-ms 500 --summary-out "$work/dead3.json" \
  > /dev/null 2> "$work/dead3_err.txt"
check "summary: sensor 3 dead, no heading from its field for 64 % of the run (dead from 10 s of 30); the 31 others ok" json_ok "$work/dead3.json" \
  "j['sensors'][3]['field']['verdict'] == 'dead' and abs(j['sensors'][3]['field']['without_heading_share'] - 0.640) < 0.03 \
   and all(s['field']['verdict'] == 'ok' for s in j['sensors'] if s['sensor'] != 3)"
check "one warning line names sensor 3: $(grep magnetometer "$work/dead3_err.txt")" test "$(grep magnetometer "$work/dead3_err.txt")" = \
  "warning: sensor 3: magnetometer repeats one reading while the sensor turns (dead?): heading from gyro and accelerometer only for 64 % of the run"
"$flexnav" shape --instrument "$work/ins/instrument.json" --imu "$work/ins/imu.csv" --base "$work/ins/base.csv" \
  --calibration "$work/chain.json" --out "$work/shape_live.csv" --truth "$work/ins/truth_centreline.csv" \
  --every-ms 500 --look-ahead-s 0 > "$work/report_live.txt"
tip=$(sed -n 's/.*tip rms \([0-9.]*\) mm.*/\1/p' "$work/report.txt")
tip_live=$(sed -n 's/.*tip rms \([0-9.]*\) mm.*/\1/p' "$work/report_live.txt")
# (5.55 against 5.64 mm on this twisted 30 s run; 0.5 mm and more on the benchmark's 120 s)
check "the look-ahead's tip ($tip mm) beats the past only ($tip_live mm)" \
  $py -c "import sys; sys.exit(0 if float('$tip') < float('$tip_live') else 1)"
for method in arcs links paper; do
  "$flexnav" shape --instrument "$work/ins/instrument.json" --imu "$work/ins/imu.csv" --method $method \
    --calibration "$work/chain.json" --out "$work/shape_$method.csv" --summary-out "$work/summary_$method.json" > /dev/null
  check "method $method writes shapes" test "$(tail -n +2 "$work/shape_$method.csv" | wc -l)" -gt 1000
done
check "the paper's method uses no magnetometer: no field entries" json_ok "$work/summary_paper.json" \
  "len(j['sensors']) == 32 and all(s['field'] is None for s in j['sensors'])"

# A loop forming (simulate --loop-bulge-mm): the live shape's loop events against the loop's truth.
"$flexnav" simulate --seconds 60 --seed 5 --twist none --loop-bulge-mm 34 --loop-times-s 20 29 45 --out "$work/loop" > /dev/null
check "simulate --loop-bulge-mm writes the loop's truth" json_ok "$work/loop/truth_loop.json" \
  "j['bulge_mm'] == 34 and max(s['tip_lag_mm'] for s in j['samples']) > 40"
"$flexnav" shape --instrument "$work/loop/instrument.json" --imu "$work/loop/imu.csv" --base "$work/loop/base.csv" \
  --calibration "$work/chain.json" --out "$work/loop_shape.csv" --loops-out "$work/loop_events.json" \
  --every-ms 500 --look-ahead-s 0 > "$work/loop_report.txt"
check "shape reports the loop forming" grep -q "loop forming from" "$work/loop_report.txt"
cat > "$work/loop_check.py" <<'PY'
import json, sys
events = [e for e in json.load(open(sys.argv[1])) if e["kind"] == "forming"]
truth = json.load(open(sys.argv[2]))
lag = {round(s["t"], 1): s["tip_lag_mm"] for s in truth["samples"]}
began = events[0]["began_s"]
errors = [abs(e["tip_lag_mm"] - lag[round(e["t"], 1)]) for e in events if e["t"] <= truth["relaxed_s"]]
print(f"began {began} s, first seen {events[0]['t']} s, tip lag error max {max(errors):.1f} mm over {len(errors)} shapes")
# began: 21.5 s measured for the 20 s start (a minimum-jerk onset; the benchmark's four seeds say
# 39.5 to 42.5 s for 40 s); the lag's error at most 4.6 mm before the gyro bias was learnt in
# motion and the heading filtered over 25 s, 5.0 mm since
sys.exit(0 if abs(began - truth["start_s"]) <= 2.0 and events[0]["t"] < truth["start_s"] + 6 and max(errors) < 6 else 1)
PY
check "the forming loop's start and tip lag match the truth ($($py "$work/loop_check.py" "$work/loop_events.json" "$work/loop/truth_loop.json"))" \
  $py "$work/loop_check.py" "$work/loop_events.json" "$work/loop/truth_loop.json"

head -1 "$work/ins/imu.csv" > "$work/empty.csv"
grep -v '^[0-9.]*,3,' "$work/ins/imu.csv" > "$work/no_sensor_3.csv"
sed '5s/^\([0-9.]*\),\([0-9]*\),[^,]*,/\1,\2,nan,/' "$work/ins/imu.csv" > "$work/nan.csv"
printf 't,x,y,z,qw,qx,qy,qz\n0,0,0,0,2,0,0,0\n' > "$work/bad_base.csv"
awk -F, -v OFS=, 'NR > 1 { $2 = "1e22" } 1' "$work/ins/base.csv" > "$work/far_base.csv"
printf 't,x,y,z,qw,qx,qy,qz\n1700000000,0,0,0,1,0,0,0\n1700000001,0,0,0,1,0,0,0\n' > "$work/other_clock.csv"
printf 't,arc_mm,x_mm,y_mm,z_mm\n999,0,0,0,0\n999,1,1,0,0\n' > "$work/other_truth.csv"
printf 't,arc_mm,x_mm,y_mm,z_mm\n5,0,0,0,0\n5,0,1,0,0\n' > "$work/bad_truth.csv"
# the rows of time 0.01 s and 0.02 s swapped
$py - "$work/ins/imu.csv" "$work/backwards.csv" <<'PY'
import sys
rows = open(sys.argv[1]).read().splitlines()
head, body = rows[0], rows[1:]
first = [r for r in body if r.startswith("0.010000,")]
second = [r for r in body if r.startswith("0.020000,")]
out = [head] + [r for r in body if r.startswith("0.000000,")] + second + first + \
      [r for r in body if not r.startswith(("0.000000,", "0.010000,", "0.020000,"))]
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
args=(--instrument "$work/ins/instrument.json" --out "$work/never.csv")
expect_error "no samples" "sensor 0 has no samples" shape "${args[@]}" --imu "$work/empty.csv"
expect_error "a sensor missing" "sensor 3 has no samples" shape "${args[@]}" --imu "$work/no_sensor_3.csv"
expect_error "a NaN sample" "nan.csv: row 4: acceleration (m/s^2) is not a number" shape "${args[@]}" --imu "$work/nan.csv"
expect_error "unknown method" "method" shape "${args[@]}" --imu "$work/ins/imu.csv" --method magic
expect_error "bad base quaternion" "not of unit length" shape "${args[@]}" --imu "$work/ins/imu.csv" --base "$work/bad_base.csv"
cp "$work/ins/imu.csv" "$work/imu_copy.csv"
expect_error "shape over its own IMU file" "is also this run's input" shape --instrument "$work/ins/instrument.json" --imu "$work/imu_copy.csv" --out "$work/imu_copy.csv"
check "the IMU file is untouched" cmp -s "$work/ins/imu.csv" "$work/imu_copy.csv"
printf 'keep\n' > "$work/kept.csv"
expect_error "a side output that cannot be written" "cannot write" shape --instrument "$work/ins/instrument.json" \
  --imu "$work/ins/imu.csv" --calibration "$work/chain.json" --out "$work/kept.csv" --sensors-out "$work/no/such/folder/s.csv"
check "the main output is still the one from before" test "$(cat "$work/kept.csv")" = "keep"
expect_error "base 1e22 mm away" "more than 1 km from the origin" shape "${args[@]}" --imu "$work/ins/imu.csv" --base "$work/far_base.csv"
expect_error "missing imu file" "imu" shape "${args[@]}" --imu "$work/none.csv"
# A cradle time longer than the still start: the start of the motion ends the cradle (3 s here).
"$flexnav" shape --instrument "$work/ins/instrument.json" --imu "$work/ins/imu.csv" --cradle-s 29 --out "$work/cradle29.csv" > /dev/null 2>&1
check "--cradle-s 29 on a 3 s still start: the motion ends the cradle" awk -F, 'NR == 2 { exit !($1 >= 3.0 && $1 < 3.6) }' "$work/cradle29.csv"
# Moving 0.5 s after the recording begins: too short a still start, and the error says how long it was.
awk -F, 'NR == 1 || $1 >= 2.5' "$work/ins/imu.csv" > "$work/late_start.csv"
expect_error "too short a still start" "rested only 0." shape "${args[@]}" --imu "$work/late_start.csv"
# Uncalibrated sensors (simulate's datasheet errors, no calibration or one that changes nothing) do
# not read the 3 s still start as rest: the error says the calibration is missing, in plain seconds.
$py - "$work/chain.json" "$work/identity.json" <<'PY'
import json, sys
chain = json.load(open(sys.argv[1]))
unit = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
for sensor in chain["sensors"]:
    for triad in ("accel", "mag"):
        sensor[triad]["offset"], sensor[triad]["matrix"] = [0, 0, 0], unit
    sensor["gyro"]["bias"], sensor["gyro"]["matrix"] = [0, 0, 0], unit
json.dump(chain, open(sys.argv[2], "w"))
PY
uncalibrated="did not rest in its cradle for the first 3 s as its uncalibrated sensors read it: no chain calibration was given"
expect_error "no calibration: the error says so" "$uncalibrated" shape "${args[@]}" --imu "$work/ins/imu.csv"
expect_error "an identity calibration: the same" "$uncalibrated" shape "${args[@]}" --imu "$work/ins/imu.csv" --calibration "$work/identity.json"
expect_error "base on another clock" "do not overlap" shape "${args[@]}" --imu "$work/ins/imu.csv" --base "$work/other_clock.csv"
expect_error "sample times going back" "sample times must increase" shape "${args[@]}" --imu "$work/backwards.csv"
expect_error "truth of another run" "no shape time matches" shape "${args[@]}" --imu "$work/ins/imu.csv" --calibration "$work/chain.json" --truth "$work/other_truth.csv"
expect_error "truth with unsorted arcs" "arcs must increase" shape "${args[@]}" --imu "$work/ins/imu.csv" --truth "$work/bad_truth.csv"
expect_error "a step too small" "step-mm" shape "${args[@]}" --imu "$work/ins/imu.csv" --step-mm 0.001
expect_error "a negative look-ahead" "look-ahead-s" shape "${args[@]}" --imu "$work/ins/imu.csv" --look-ahead-s -1
expect_error "a look-ahead without the memory" "needs the smooth method" shape "${args[@]}" --imu "$work/ins/imu.csv" --method arcs --look-ahead-s 5
check "bad inputs wrote nothing" test ! -e "$work/never.csv"
finish shape
