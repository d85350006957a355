#!/usr/bin/env bash
# flexnav calibrate as a user runs it: the real accelerometer log, a simulated chain, the
# Fig. 2 plot, and every bad input the issue lists (one line on stderr, nothing written).
set -uo pipefail
flexnav="$1"
source_dir="$2"
source "$(dirname "$0")/check_lib.sh"


ck="$source_dir/resources/calibration/ck_acc_log.csv"
check "calibrate --help" "$flexnav" calibrate --help > /dev/null
"$flexnav" calibrate --input "$ck" --columns ax,ay,az --model full --all-samples --out "$work/full.json" > "$work/full.txt"
check "full model on the real log exits 0" test $? -eq 0
check "full JSON has the contract's fields" json_ok "$work/full.json" \
  "all(k in j for k in ['model','offset','matrix','reference_norm','rms_norm_error_rel','samples_used','converged','warnings']) and len(j['matrix'])==3 and len(j['offset'])==3"
check "full model: spread <= 0.395 %" json_ok "$work/full.json" "j['rms_norm_error_rel'] <= 0.00395 and j['samples_used'] == 16000"
"$flexnav" calibrate --input "$ck" --model paper --all-samples --out "$work/paper.json" > /dev/null
check "paper model: spread <= 0.40 %, diagonal matrix" json_ok "$work/paper.json" "j['rms_norm_error_rel'] <= 0.0040 and j['matrix'][0][1] == 0 and j['model'] == 'paper'"

env -u DISPLAY "$flexnav" calibrate --input "$ck" --out "$work/still.json" --plot "$work/fig2.png" > /dev/null 2>&1
check "plot written (under an X server of its own)" test -s "$work/fig2.png"
check "plot is 1400x600" test "$(od -An -tu1 -j16 -N8 "$work/fig2.png" | awk '{print $3*256+$4 "x" $7*256+$8}')" = "1400x600"

"$flexnav" simulate --scenario calibration --seconds 45 --rate 100 --out "$work/sim" > /dev/null 2>&1
"$flexnav" calibrate --chain --input "$work/sim/imu.csv" --out "$work/chain.json" > "$work/chain.txt"
check "chain calibration exits 0" test $? -eq 0
check "chain has 32 sensors with accel, gyro, mag" json_ok "$work/chain.json" \
  "len(j['sensors']) == 32 and all(set(['accel','gyro','mag']) <= set(s) for s in j['sensors'])"
check "chain: dip within 1 deg of 65" json_ok "$work/chain.json" "all(abs(s['mag']['dip_deg'] - 65) < 1 for s in j['sensors'])"
# The same session through the virtual microcontroller and `record`, calibrated from the recording.
stream_and_record() {  # stream_and_record OUT.fnrec [record options...]
  local rec="$1"; shift
  "$flexnav" simulate --scenario calibration --seconds 45 --rate 100 --stream pty --motion scenario --speed 20 \
    --out "$work/sim_pty" > "$work/pty.txt" 2> /dev/null &
  local pid=$! dev="" i
  for i in $(seq 50); do dev=$(head -1 "$work/pty.txt" 2> /dev/null); [ -n "$dev" ] && break; sleep 0.1; done
  "$flexnav" record --device "$dev" --out "$rec" "$@" > /dev/null 2>&1
  wait $pid
}
stream_and_record "$work/cal.fnrec" --instrument "$work/sim/instrument.json"
"$flexnav" calibrate --chain --input "$work/cal.fnrec" --out "$work/chain_rec.json" > /dev/null
check "chain calibration from the recording: 32 sensors, dip within 1 deg of 65" json_ok "$work/chain_rec.json" \
  "len(j['sensors']) == 32 and all(abs(s['mag']['dip_deg'] - 65) < 1 for s in j['sensors'])"
check "the recording's calibration matches the CSV's (accelerometer offsets within 0.01 m/s^2)" $py -c "
import json; a = json.load(open('$work/chain.json'))['sensors']; b = json.load(open('$work/chain_rec.json'))['sensors']
import sys; sys.exit(0 if all(max(abs(x - y) for x, y in zip(p['accel']['offset'], q['accel']['offset'])) < 0.01 for p, q in zip(a, b)) else 1)"
stream_and_record "$work/bare.fnrec"
expect_error "a recording without its instrument" "has no instrument" calibrate --chain --input "$work/bare.fnrec" --out "$work/never.json"
awk -F, 'NR == 1 || $2 == 0' "$work/sim/imu.csv" > "$work/sensor0.csv"
"$flexnav" calibrate --input "$work/sensor0.csv" --columns ax,ay,az --reference-norm 9.80665 --out "$work/acc0.json" > /dev/null
"$flexnav" calibrate --input "$work/sensor0.csv" --columns mx,my,mz --accel-calibration "$work/acc0.json" --out "$work/mag0.json" > /dev/null
check "magnetometer with its accelerometer: dip within 1.5 deg of 65, field reported" json_ok "$work/mag0.json" \
  "abs(j['dip_deg'] - 65) < 1.5 and 45 < j['field_magnitude'] < 55"
"$flexnav" calibrate --gyro --input "$work/sim/imu.csv" --out "$work/gyro.json" > /dev/null 2>&1
check "gyro bias JSON" json_ok "$work/gyro.json" "len(j['bias']) == 3 and j['still_samples'] > 1000"

# Bad inputs: each one clear line, non-zero, no file.
: > "$work/empty.csv"
printf 'ax,ay\n1,2\n' > "$work/two_columns.csv"
$py - "$ck" "$work" <<'PYEOF'
import math, random, sys
ck, work = sys.argv[1], sys.argv[2]
rows = open(ck).read().splitlines()
with open(work + "/nan.csv", "w") as f:
    f.write("\n".join(rows[:500] + ["0.1,nan,0.9"] + rows[500:1000]) + "\n")
random.seed(1)
with open(work + "/one_orientation.csv", "w") as f:
    f.write("ax,ay,az\n" + "".join("%f,%f,%f\n" % (0.02 + random.gauss(0, 0.002), -0.1 + random.gauss(0, 0.002), 0.99 + random.gauss(0, 0.002)) for _ in range(2000)))
with open(work + "/one_plane.csv", "w") as f:
    f.write("ax,ay,az\n" + "".join("%f,%f,%f\n" % (math.cos(0.003 * i), math.sin(0.003 * i), 0.01 + random.gauss(0, 0.001)) for i in range(2000)))
with open(work + "/saturated.csv", "w") as f:
    f.write("ax,ay,az\n" + "".join("2.0,-2.0,2.0\n" for _ in range(2000)))
PYEOF
expect_error "empty file" "empty file" calibrate --input "$work/empty.csv" --out "$work/never.json"
expect_error "missing columns" "missing column(s) az" calibrate --input "$work/two_columns.csv" --out "$work/never.json"
expect_error "NaN rows" "not a number" calibrate --input "$work/nan.csv" --all-samples --out "$work/never.json"
expect_error "one orientation only" "rotate the sensor through more orientations" calibrate --input "$work/one_orientation.csv" --all-samples --out "$work/never.json"
expect_error "samples in one plane" "rotate the sensor through more orientations" calibrate --input "$work/one_plane.csv" --all-samples --out "$work/never.json"
expect_error "all samples saturated" "saturated" calibrate --input "$work/saturated.csv" --full-scale 2 --out "$work/never.json"
expect_error "unknown model" "model" calibrate --input "$ck" --model magic --out "$work/never.json"
expect_error "missing input" "input" calibrate --input "$work/none.csv" --out "$work/never.json"
expect_error "gyro and chain together" "cannot be combined" calibrate --gyro --chain --input "$ck" --out "$work/never.json"
expect_error "gyro never still" "no still period" calibrate --gyro --input "$work/one_plane.csv" --columns ax,ay,az --out "$work/never.json"
check "bad inputs wrote nothing" test ! -e "$work/never.json"

finish calibrate
