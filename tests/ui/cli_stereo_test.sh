#!/usr/bin/env bash
# The optical tracker end to end as a user runs it: virtual chessboard pairs -> stereo-calibrate
# -> triangulate ArUco and bright markers -> register against their true positions; plus the
# digitizer input and the refusals.
set -uo pipefail
flexnav="$1"
source "$(dirname "$0")/check_lib.sh"

"$flexnav" simulate-stereo --scene chessboard --pairs 6 --out "$work/cal" > /dev/null
"$flexnav" stereo-calibrate --left "$work/cal/left_*.png" --right "$work/cal/right_*.png" --board 9x6 --square-mm 30 \
  --out "$work/stereo.json" > "$work/cal.txt"
check "stereo-calibrate exits 0" test $? -eq 0
check "stereo.json has the contract's fields" json_ok "$work/stereo.json" \
  "all(k in j for k in ['rms_px','image_size','K_left','D_left','K_right','D_right','R','T','pairs_used'])"
check "rms <= 0.5 px, baseline 120 mm" json_ok "$work/stereo.json" \
  "j['rms_px'] <= 0.5 and abs(abs(j['T'][0][0]) - 120) < 1 and j['pairs_used'] == 6"

"$flexnav" simulate-stereo --scene charuco --pairs 5 --out "$work/charuco" > /dev/null
"$flexnav" stereo-calibrate --left "$work/charuco/left_*.png" --right "$work/charuco/right_*.png" --board 7x5 --square-mm 35 \
  --charuco --out "$work/stereo_charuco.json" > /dev/null
check "ChArUco calibration: rms <= 0.5 px, baseline 120 mm" json_ok "$work/stereo_charuco.json" \
  "j['rms_px'] <= 0.5 and abs(abs(j['T'][0][0]) - 120) < 1 and j['pairs_used'] == 5"

for kind in aruco blobs; do
  "$flexnav" simulate-stereo --scene $kind --out "$work/$kind" > /dev/null
  "$flexnav" triangulate --stereo "$work/stereo.json" --left "$work/$kind/left_00.png" --right "$work/$kind/right_00.png" \
    --markers $kind --out "$work/$kind/points.csv" > /dev/null
  check "$kind: triangulate exits 0" test $? -eq 0
  check "$kind: 6 markers" test "$(tail -n +2 "$work/$kind/points.csv" | wc -l)" -eq 6
  "$flexnav" register --fixed "$work/$kind/points.csv" --moving "$work/$kind/truth.csv" --out "$work/$kind/T.json" > /dev/null
  check "$kind: registered to the truth within 1 mm FRE" json_ok "$work/$kind/T.json" "j['fre_rms_mm'] < 1.0"
done

printf 'F1,0,0,0\nF2,100,0,0\nbad line\nF3,0,100,0\n' > "$work/stylus.txt"
"$flexnav" digitize --device "$work/stylus.txt" --out "$work/stylus.fcsv" > /dev/null
check "digitize a file into .fcsv" grep -q ",F3," "$work/stylus.fcsv"

expect_error "board spec" "COLUMNSxROWS" stereo-calibrate --left "$work/cal/left_*.png" --right "$work/cal/right_*.png" --board 9by6 --square-mm 30 --out "$work/never.json"
expect_error "a board too large to allocate" "2 to 100 each" stereo-calibrate --left "$work/cal/left_*.png" --right "$work/cal/right_*.png" --board 100000x100000 --square-mm 30 --out "$work/never.json"
expect_error "a board with a third size" "COLUMNSxROWS" stereo-calibrate --left "$work/cal/left_*.png" --right "$work/cal/right_*.png" --board 9x6x2 --square-mm 30 --out "$work/never.json"
expect_error "no images" "no files match" stereo-calibrate --left "$work/none_*.png" --right "$work/none_*.png" --board 9x6 --square-mm 30 --out "$work/never.json"
expect_error "wrong board size" "only 0 pairs" stereo-calibrate --left "$work/cal/left_*.png" --right "$work/cal/right_*.png" --board 7x4 --square-mm 30 --out "$work/never.json"
expect_error "not an image" "not an image" triangulate --stereo "$work/stereo.json" --left "$work/stylus.txt" --right "$work/stylus.txt" --markers aruco --out "$work/never.csv"
expect_error "no markers seen" "no aruco markers" triangulate --stereo "$work/stereo.json" --left "$work/cal/left_00.png" --right "$work/cal/right_00.png" --markers aruco --out "$work/never.csv"
expect_error "digitizer with nothing" "no points received" digitize --device /dev/null --out "$work/never.csv"
expect_error "a square a light year wide" "--square-mm: Value 1e308 not in range" stereo-calibrate --left "$work/cal/left_*.png" --right "$work/cal/right_*.png" --board 9x6 --square-mm 1e308 --out "$work/never.json"
head -c 3000 "$work/cal/left_00.png" > "$work/cut.png"
expect_error "a truncated PNG, without libpng's own line" "cut.png: damaged PNG: truncated" triangulate --stereo "$work/stereo.json" --left "$work/cut.png" --right "$work/cal/right_00.png" --markers aruco --out "$work/never.csv"
expect_error "fiducials to a file of no known format" "unknown fiducial format" digitize --device "$work/stylus.txt" --out "$work/never.txt"
printf 'A,1,2,3\nB,4,5,6\nA,1.5,2,3\n' > "$work/again.txt"
"$flexnav" digitize --device "$work/again.txt" --out "$work/again.csv" > "$work/again.log"
check "a point touched again: the last touch kept, said" grep -q "2 points, 1 touched again" "$work/again.log"
check "a point touched again: one row per label" test "$(grep -c '^A,1.5' "$work/again.csv")" -eq 1
expect_error "digitizer TCP refused" "cannot connect" digitize --device tcp://127.0.0.1:1 --out "$work/never.csv"
check "bad inputs wrote nothing" test ! -e "$work/never.json" -a ! -e "$work/never.csv" -a ! -e "$work/never.txt"
finish stereo
