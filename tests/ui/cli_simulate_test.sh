#!/usr/bin/env bash
# flexnav simulate and mesh-info as a user runs them: outputs, counts, and bad inputs (each must
# fail with one line on stderr and leave no output file behind); every subcommand's --help.
set -uo pipefail
flexnav="$1"
source_dir="$2"
source "$(dirname "$0")/check_lib.sh"

check "--help" "$flexnav" --help > /dev/null
check "simulate --help" "$flexnav" simulate --help > /dev/null
check "mesh-info --help" "$flexnav" mesh-info --help > /dev/null
# Every subcommand's help, as --help lists them: no escaped newline printed as the two characters \n.
help_has_no_escaped_newline() { "$flexnav" "$@" --help > "$work/help.txt" && ! grep -qF '\n' "$work/help.txt"; }
subcommands=$("$flexnav" --help | sed -n 's/^  \([a-z][a-z-]*\)  .*/\1/p')
check "--help lists the 19 subcommands, 21 with VTK ($(echo $subcommands | wc -w))" test "$(echo $subcommands | wc -w)" -ge 19
check "--help names each subcommand once" test "$(echo $subcommands | tr ' ' '\n' | sort -u | wc -w)" -eq "$(echo $subcommands | wc -w)"
longest_help_line() { "$flexnav" --help | awk '{ if (length($0) > m) m = length($0) } END { print m }'; }
check "--help: every line under 100 characters ($(longest_help_line))" test "$(longest_help_line)" -lt 100
check "--help: one line a subcommand, so no more than 60 lines ($("$flexnav" --help | wc -l))" test "$("$flexnav" --help | wc -l)" -le 60
for group in "The demo and the simulator" "Device and recording" "Calibration and orientation" "Shape" "Registration"; do
  check "--help groups: $group" grep -qx "$group:" <("$flexnav" --help)
done
check "flexnav --help: no literal \\n" help_has_no_escaped_newline
for sub in $subcommands; do check "$sub --help: no literal \\n" help_has_no_escaped_newline "$sub"; done
project_version="$(sed -n 's/^project(FlexNav VERSION \([0-9.]*\).*/\1/p' "$source_dir/CMakeLists.txt")"
check "--version is CMakeLists.txt's ($project_version)" test "$("$flexnav" --version)" = "flexnav $project_version"

# A short cradle run and a short insertion run: every file, the right number of rows.
"$flexnav" simulate --scenario cradle --seconds 10 --rate 50 --out "$work/cradle" > "$work/log.txt" 2>&1
check "cradle run exits 0" test $? -eq 0
check "imu.csv has 501 x 32 rows + header" test "$(wc -l < "$work/cradle/imu.csv")" -eq $((501 * 32 + 1))
check "imu.csv header" test "$(head -1 "$work/cradle/imu.csv")" = "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz"
check "truth centreline every 1 mm, 21 times" test "$(wc -l < "$work/cradle/truth_centreline.csv")" -eq $((21 * 1601 + 1))
check "base.csv has 501 rows + header" test "$(wc -l < "$work/cradle/base.csv")" -eq 502
"$flexnav" simulate --seconds 12 --rate 20 --seed 3 --out "$work/ins" > /dev/null 2>&1
check "insertion run exits 0" test $? -eq 0
"$flexnav" simulate --seconds 12 --rate 20 --seed 3 --out "$work/ins2" > /dev/null 2>&1
check "same seed, same data" cmp -s "$work/ins/imu.csv" "$work/ins2/imu.csv"
check "no temporary files left" test -z "$(find "$work/ins" -name '*.tmp.*')"
# The handle is twisted by default: the sensors turn about the shaft, the centreline does not.
"$flexnav" simulate --seconds 12 --rate 20 --seed 3 --twist none --out "$work/straight" > /dev/null 2>&1
check "--twist none: the same centreline" cmp -s "$work/ins/truth_centreline.csv" "$work/straight/truth_centreline.csv"
check "--twist none: other sensor readings" bash -c "! cmp -s '$work/ins/imu.csv' '$work/straight/imu.csv'"
check "mesh-info counts the colon's triangles" grep -q '"triangles": 20000' <("$flexnav" mesh-info "$source_dir/resources/anatomy/EdinGCA_3D_00090/large_intestine_20k.stl")

# Bad inputs.
printf '{"name":"x","length_mm":100,"diameter_mm":5,"sensors":[{"id":0,"arc_mm":60},{"id":1,"arc_mm":30}]}' > "$work/unsorted.json"
printf '{"name":"x","length_mm":100,"diameter_mm":5,"sensors":[]}' > "$work/empty.json"
printf '{"points": [[0,0,0],[1,0,0]]}' > "$work/short_path.json"
printf 'not a mesh' > "$work/bad.stl"
expect_error "unsorted sensor arcs" "strictly increasing" simulate --instrument "$work/unsorted.json" --out "$work/bad1"
expect_error "no sensors" "no sensors" simulate --instrument "$work/empty.json" --out "$work/bad2"
expect_error "missing instrument file" "instrument" simulate --instrument "$work/none.json" --out "$work/bad3"
expect_error "path too short" "too short" simulate --path "$work/short_path.json" --out "$work/bad4"
expect_error "unknown scenario" "scenario" simulate --scenario flying --out "$work/bad5"
expect_error "unknown twist" "twist" simulate --twist sideways --out "$work/bad6"
expect_error "entry pitch out of range" "entry-pitch-deg" simulate --entry-pitch-deg 95 --out "$work/bad7"
# NaN and infinity pass a range check (no comparison is true for NaN): every FLOAT option refuses them.
expect_error "NaN seconds" "--seconds: expected a finite number, got 'nan'" simulate --seconds nan --out "$work/bad8"
expect_error "NaN rate" "expected a finite number" simulate --rate nan --out "$work/bad9"
expect_error "infinite field" "--field-uT: " simulate --field-uT inf --out "$work/bad10"  # its range check answers first
expect_error "calibrate: NaN gravity" "--gravity: expected a finite number" calibrate --chain --gravity nan \
  --input "$source_dir/resources/calibration/ck_acc_log.csv" --out "$work/never.json"
expect_error "record: NaN seconds" "--seconds: expected a finite number" record --device /dev/null --seconds nan --out "$work/never.fnrec"
printf 'label,x,y,z\nA,0,0,0\nB,10,0,0\nC,0,10,0\n' > "$work/fid.csv"
expect_error "register: NaN FLE" "--fle-mm: expected a finite number" register --fixed "$work/fid.csv" --moving "$work/fid.csv" \
  --fle-mm nan --out "$work/never.json"
check "none of the refused runs wrote anything" test ! -e "$work/never.json" -a ! -e "$work/never.fnrec" -a ! -e "$work/bad8"
# A steep entry: the path turned about its start, its lead 65 deg down; the base follows it.
"$flexnav" simulate --seconds 12 --rate 20 --seed 3 --entry-pitch-deg -65 --out "$work/steep" > /dev/null 2>&1
check "a steep entry: the base points 50-70 deg down" $py -c "
import csv, math
r = next(csv.DictReader(open('$work/steep/base.csv')))
w, x, y, z = (float(r[k]) for k in ('qw', 'qx', 'qy', 'qz'))
down = -math.degrees(math.asin(2 * (x * z - w * y)))
raise SystemExit(0 if 50 < down < 70 else 1)"
expect_error "duration out of range" "seconds" simulate --seconds 1 --out "$work/bad6"
expect_error "unwritable output folder" "cannot write" simulate --seconds 10 --rate 10 --out /proc/flexnav
expect_error "not a mesh" "cannot read mesh" mesh-info "$work/bad.stl"
check "bad runs wrote nothing" test ! -e "$work/bad1" -a ! -e "$work/bad2" -a ! -e "$work/bad4"

finish CLI
