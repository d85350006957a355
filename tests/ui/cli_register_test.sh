#!/usr/bin/env bash
# flexnav register as a user runs it: a known rigid transform recovered from fiducial files in
# each format, the predicted TRE, and the refusals (one line on stderr, nothing written).
set -uo pipefail
flexnav="$1"
source "$(dirname "$0")/check_lib.sh"

# Cradle fiducials (instrument frame) and the same points seen by the tracker: rotated 30 deg
# about z and moved by (100, 200, 300) mm; the tracker file is Slicer .mrk.json in RAS.
cat > "$work/instrument.csv" <<'CSV'
label,x,y,z
F1,0,0,0
F2,120,0,5
F3,0,80,-4
F4,110,75,12
F5,60,40,45
CSV
$py - "$work" <<'PYEOF'
import json, math, sys
work = sys.argv[1]
pts = [l.split(",") for l in open(work + "/instrument.csv").read().split()[1:]]
c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
cps = [{"label": p[0], "position": [c*float(p[1]) - s*float(p[2]) + 100, s*float(p[1]) + c*float(p[2]) + 200, float(p[3]) + 300]} for p in pts]
json.dump({"markups": [{"type": "Fiducial", "coordinateSystem": "RAS", "controlPoints": cps}]}, open(work + "/tracker.mrk.json", "w"))
PYEOF
check "register --help" "$flexnav" register --help > /dev/null
"$flexnav" register --fixed "$work/tracker.mrk.json" --moving "$work/instrument.csv" --out "$work/T.json" --fle-mm 0.3 > "$work/log.txt"
check "rigid registration exits 0" test $? -eq 0
check "JSON has the contract's fields" json_ok "$work/T.json" \
  "all(k in j for k in ['mode','matrix','fre_rms_mm','residuals_mm','tre_rms_mm','warnings']) and len(j['matrix']) == 4"
check "recovers the rotation and translation" json_ok "$work/T.json" \
  "abs(j['matrix'][0][0] - 0.8660254037844387) < 1e-9 and abs(j['matrix'][1][3] - 200) < 1e-9 and j['fre_rms_mm'] < 1e-9"
check "predicted TRE at the centroid is below the FLE" json_ok "$work/T.json" "0 < j['tre_rms_mm'] < 0.3"
check "residuals by label" json_ok "$work/T.json" "sorted(j['residuals_mm']) == ['F1','F2','F3','F4','F5']"
"$flexnav" register --fixed "$work/tracker.mrk.json" --moving "$work/instrument.csv" --mode affine --out "$work/A.json" > /dev/null
check "affine mode (paper eq. 13)" json_ok "$work/A.json" "j['mode'] == 'affine' and j['fre_rms_mm'] < 1e-9"

# Compose: the model sits 50 mm along x in the tracker frame, so InstrumentToModel is
# InstrumentToTracker moved back by 50 mm.
printf '{"matrix": [[1,0,0,50],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}' > "$work/M.json"
"$flexnav" frames --set InstrumentToTracker="$work/T.json" --set ModelToTracker="$work/M.json" --get InstrumentToModel --out "$work/IM.json" > /dev/null
check "frames composes InstrumentToModel" json_ok "$work/IM.json" "abs(j['matrix'][0][3] - 50) < 1e-9 and abs(j['matrix'][1][3] - 200) < 1e-9"
expect_error "frames: bad name" "FromToTo" frames --set badname="$work/M.json" --get InstrumentToModel --out "$work/never.json"
expect_error "frames: not connected" "no chain of transforms" frames --set ModelToTracker="$work/M.json" --get InstrumentToModel --out "$work/never.json"
printf '{"matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0.1,0,0,1]]}' > "$work/projective.json"
expect_error "frames: a projective bottom row" "bottom row must be 0 0 0 1" frames --set AToB="$work/projective.json" --get AToB --out "$work/never.json"
printf '{"matrix": [[1,0,0,"x"],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}' > "$work/text_entry.json"
expect_error "frames: text in the matrix, in FlexNav's words" "expected a number, found a string" frames --set AToB="$work/text_entry.json" --get AToB --out "$work/never.json"

# Refusals.
printf 'label,x,y,z\nF1,0,0,0\nF2,1,0,0\n' > "$work/two.csv"
printf 'label,x,y,z\nF1,0,0,0\nF2,10,10,10\nF3,20,20,20\nF4,30,30,30\n' > "$work/line.csv"
printf 'label,x,y,z\nF1,0,0,0\nF2,10,0,0\nF3,0,10,0\nF4,10,10,0\n' > "$work/plane.csv"
printf 'label,x,y,z\nF1,0,0,0\nF2,10,0,0\nF3,0,10,0\nF9,10,10,0\n' > "$work/other_labels.csv"
printf 'label,x,y,z\nF1,0,0,0\nF2,10,0,0\nF3,0,nan,0\n' > "$work/nan.csv"
printf 'label,x,y,z\nF1,0,0,0\nF2,0,0,0\nF3,0,10,0\n' > "$work/dup.csv"
expect_error "too few fiducials" "needs at least 3" register --fixed "$work/two.csv" --moving "$work/two.csv" --out "$work/never.json"
expect_error "collinear" "collinear" register --fixed "$work/line.csv" --moving "$work/line.csv" --out "$work/never.json"
expect_error "coplanar for affine" "coplanar" register --fixed "$work/plane.csv" --moving "$work/plane.csv" --mode affine --out "$work/never.json"
expect_error "labels that do not match" "labels do not match" register --fixed "$work/plane.csv" --moving "$work/other_labels.csv" --out "$work/never.json"
expect_error "NaN" "not a number" register --fixed "$work/nan.csv" --moving "$work/nan.csv" --out "$work/never.json"
expect_error "duplicate points" "same place" register --fixed "$work/dup.csv" --moving "$work/dup.csv" --out "$work/never.json"
expect_error "unknown mode" "mode" register --fixed "$work/plane.csv" --moving "$work/plane.csv" --mode projective --out "$work/never.json"
check "bad inputs wrote nothing" test ! -e "$work/never.json"
finish register
