#!/usr/bin/env bash
# flexnav orient and eval-orientation as a user runs them, on the BROAD excerpts, with bad inputs.
set -uo pipefail
flexnav="$1"
source_dir="$2"
source "$(dirname "$0")/check_lib.sh"
trial="$source_dir/tests/data/broad/01_undisturbed_slow_rotation_A.csv"

check "orient --help" "$flexnav" orient --help > /dev/null
"$flexnav" orient --input "$trial" --method ahrs --out "$work/q.csv" > /dev/null
check "orient exits 0" test $? -eq 0
check "one row per input row" test "$(tail -n +2 "$work/q.csv" | wc -l)" -eq "$(grep -v '^#' "$trial" | tail -n +2 | wc -l)"
check "header t,qw,qx,qy,qz" test "$(head -1 "$work/q.csv")" = "t,qw,qx,qy,qz"
"$flexnav" eval-orientation --estimate "$work/q.csv" --reference "$trial" > "$work/eval.txt"
check "eval-orientation prints the three errors" grep -q "01_undisturbed_slow_rotation_A" "$work/eval.txt"
"$flexnav" eval-orientation --batch "$source_dir/tests/data/broad" --method paper > "$work/batch.txt"
check "batch mode prints a mean" grep -q "mean over 2 trials" "$work/batch.txt"
"$flexnav" eval-orientation --batch "$source_dir/tests/data/broad" --loto > "$work/loto.txt" 2> "$work/loto_progress.txt"
check "--loto exits 0" test $? -eq 0
check "--loto: each held-out excerpt with its chosen constants" grep -q "^28_disturbed_stationary_magnet_A .*tau_mag_s" "$work/loto.txt"
check "--loto prints the leave-one-out mean" grep -q "^LOTO mean over 2 trials" "$work/loto.txt"
check "--loto prints the defaults' in-sample mean" grep -q "^in-sample, the defaults .*1.44" "$work/loto.txt"
check "--loto counts the folds keeping each default" grep -q "folds keeping the default: tau_mag_s .* of 2" "$work/loto.txt"
check "--loto's progress goes to stderr" grep -q "scored 12 of 12 sets" "$work/loto_progress.txt"

# The replay smoother: one orientation per row; on the excerpts its inclination beats the live AHRS's
# (0.29 -> 0.26 deg), the heading the same; chosen leaving one excerpt out too.
"$flexnav" orient --input "$trial" --smooth --out "$work/q_smooth.csv" --summary-out "$work/smooth.json" > "$work/smooth.txt"
check "orient --smooth: one row per input row" test "$(tail -n +2 "$work/q_smooth.csv" | wc -l)" -eq "$(grep -v '^#' "$trial" | tail -n +2 | wc -l)"
check "orient --smooth: says so" grep -q "orientations (ahrs, smoothed)" "$work/smooth.txt"
check "orient --smooth: the summary says so" json_ok "$work/smooth.json" "j['smoothed'] is True and j['field']['verdict'] == 'ok'"
"$flexnav" eval-orientation --batch "$source_dir/tests/data/broad" > "$work/live.txt"
"$flexnav" eval-orientation --batch "$source_dir/tests/data/broad" --smooth > "$work/smoothed.txt"
check "eval-orientation --smooth: inclination below the live AHRS's, heading the same" $py -c "
import sys
def mean(f): return [float(x) for x in [l for l in open(f) if l.startswith('mean over 2')][0].split()[4:7]]
live, smooth = mean('$work/live.txt'), mean('$work/smoothed.txt')
print('live', live, 'smoothed', smooth)
sys.exit(0 if smooth[2] < live[2] and abs(smooth[1] - live[1]) < 0.02 else 1)"
"$flexnav" eval-orientation --batch "$source_dir/tests/data/broad" --loto --smooth > "$work/loto_smooth.txt" 2> /dev/null
check "--loto --smooth: scored through the smoother, a leave-one-out mean" \
  grep -q "^LOTO mean over 2 trials" "$work/loto_smooth.txt" && grep -q "replay smoother" "$work/loto_smooth.txt"

# The summary's field entry: the trial's magnetometer gives the heading; with a 200 uT magnet fixed
# to the sensor from 35 s (as it begins to turn, 20 of the 55 s), it is named, and a warning says so.
"$flexnav" orient --input "$trial" --out "$work/q_ok.csv" --summary-out "$work/ok.json" > /dev/null 2> "$work/ok_err.txt"
check "summary: the magnetometer is ok (no heading for 1.6 % of the trial)" json_ok "$work/ok.json" \
  "j['samples'] == 15715 and j['field']['verdict'] == 'ok' and j['field']['without_heading_share'] < 0.03"
check "no warning for it" test ! -s "$work/ok_err.txt"
awk -F, -v OFS=, '/^#/ || /^t,/ { print; next } $1 >= 35 { $8 += 120; $9 -= 60; $10 += 148 } { print }' "$trial" > "$work/magnet.csv"
"$flexnav" orient --input "$work/magnet.csv" --out "$work/q_magnet.csv" --summary-out "$work/magnet.json" > /dev/null 2> "$work/magnet_err.txt"
check "summary: the magnet's field turns with the sensor; no heading from it for 36 % of the trial" json_ok "$work/magnet.json" \
  "j['field']['verdict'] == 'follows_sensor' and abs(j['field']['without_heading_share'] - 0.364) < 0.02 and j['field']['seconds']['follows_sensor'] > 17"
check "one warning line: $(cat "$work/magnet_err.txt")" test "$(cat "$work/magnet_err.txt")" = \
  "warning: magnetometer reads a field that turns with the sensor, not with the world (a magnet on it or close to it?): heading from gyro and accelerometer only for 36 % of the run"
"$flexnav" orient --input "$work/magnet.csv" --method paper --out "$work/q_paper.csv" --summary-out "$work/paper.json" > /dev/null
check "the paper's method uses no magnetometer: no field entry" json_ok "$work/paper.json" "j['field'] is None"

"$flexnav" trajectory --input "$trial" --method zupt --out "$work/r.csv" > /dev/null
check "trajectory: one position per sample" test "$(tail -n +2 "$work/r.csv" | wc -l)" -eq "$(grep -v '^#' "$trial" | tail -n +2 | wc -l)"
check "trajectory header" test "$(head -1 "$work/r.csv")" = "t,x_mm,y_mm,z_mm,at_rest"
check "trajectory: at rest 3 s into the still start (the rest test settles for 1.5 s, then 1 s steady)" test "$(awk -F, 'NR > 1 && $1 >= 3.0 { print $5; exit }' "$work/r.csv")" = "1"

printf 't,gyr_x,gyr_y\n0,1,2\n' > "$work/columns.csv"
printf 't,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n0,0,0,0,0,0,9.8,20,0,-40\n0,0,0,0,0,0,9.8,20,0,-40\n' > "$work/time.csv"
expect_error "missing columns" "missing column(s) gyr_z" orient --input "$work/columns.csv" --out "$work/never.csv"
expect_error "time not increasing" "time does not increase" orient --input "$work/time.csv" --out "$work/never.csv"
expect_error "unknown method" "method" orient --input "$trial" --method magic --out "$work/never.csv"
expect_error "--loto needs a batch" "--loto needs --batch" eval-orientation --loto
expect_error "--loto is for the AHRS" "not with --method paper" eval-orientation --batch "$source_dir/tests/data/broad" --loto --method paper
expect_error "--smooth is the AHRS's" "--smooth goes with --method ahrs" orient --input "$trial" --method paper --smooth --out "$work/never.csv"
expect_error "--smooth scores a batch" "--smooth needs --batch" eval-orientation --smooth --estimate "$work/q.csv" --reference "$trial"
expect_error "--with-sim needs --loto" "go with --loto" eval-orientation --batch "$source_dir/tests/data/broad" --with-sim
expect_error "unknown grid" "grid" eval-orientation --batch "$source_dir/tests/data/broad" --loto --grid huge
expect_error "eval needs inputs" "give --estimate and --reference" eval-orientation --estimate "$work/q.csv"
expect_error "reference without ground truth" "missing column(s) opt_qw" eval-orientation --estimate "$work/q.csv" --reference "$work/q.csv"
expect_error "trajectory: unknown method" "method" trajectory --input "$trial" --method magic --out "$work/never.csv"
expect_error "trajectory: time not increasing" "time does not increase" trajectory --input "$work/time.csv" --out "$work/never.csv"
expect_error "a summary that cannot be written" "cannot write" orient --input "$trial" --out "$work/never.csv" --summary-out "$work/no/such/folder/s.json"
check "bad inputs wrote nothing" test ! -e "$work/never.csv"
finish orient
