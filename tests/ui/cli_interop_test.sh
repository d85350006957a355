#!/usr/bin/env bash
# 3D Slicer and PLUS files as a user meets them: a recording's poses exported as a PLUS sequence, a
# base track recorded by PlusServer (written here as PlusServer writes it, a few frames MISSING)
# imported and used as the tracked base of a shape, the colon midline as a Slicer curve and back;
# bad inputs.
set -uo pipefail
flexnav="$1" resources="$2"
source "$(dirname "$0")/check_lib.sh"
rec="$resources/recordings/virtual_colonoscope_1.5s.fnrec"

# With the default 3 s cradle the sample, moving from its first frame, goes without one: its shapes
# are not to be trusted (docs/shape.md), their sensors' poses written INVALID, the base's OK.
"$flexnav" replay "$rec" --export-mha "$work/doubted.seq.mha" > "$work/doubted.log" 2>&1
check "export: 10 shapes (0.5 to 1.4 s, every 100 ms)" grep -q "wrote $work/doubted.seq.mha (10 frames)" "$work/doubted.log"
check "export: a warning that the 10 are not to be trusted, and why" \
  grep -q "^warning: 10 of 10 shapes are not to be trusted (from 0.5 s; .*): no cradle reference" "$work/doubted.log"
"$flexnav" import-mha "$work/doubted.seq.mha" > "$work/doubted.json"
check "list: the base OK in all 10 frames, the 32 sensors in none (INVALID)" json_ok "$work/doubted.json" \
  "[t := j['transforms']] and len(t) == 33 and t.pop('BaseToTrackerTransform') == {'frames': 10, 'ok': 10} and
   all(v == {'frames': 10, 'ok': 0} for v in t.values())"
check "INVALID, not MISSING" test "$(grep -c 'TransformStatus = INVALID$' "$work/doubted.seq.mha")" -eq 320
# No cradle planned (--cradle-s 0): every shape from the first frame, trusted.
"$flexnav" replay "$rec" --export-mha "$work/poses.seq.mha" --cradle-s 0 > "$work/export.log" 2>&1
check "export --cradle-s 0: 15 shapes (0.0 to 1.4 s), no warning" sh -c \
  "grep -q 'wrote $work/poses.seq.mha (15 frames)' '$work/export.log' && ! grep -q warning '$work/export.log'"
"$flexnav" import-mha "$work/poses.seq.mha" > "$work/list.json"
check "list: the base and 32 sensors, each OK in all 15 frames" json_ok "$work/list.json" \
  "j['frames'] == 15 and len(j['transforms']) == 33 and all(v == {'frames': 15, 'ok': 15} for v in j['transforms'].values())"
"$flexnav" import-mha "$work/poses.seq.mha" --transform Sensor31ToTracker --out "$work/sensor31.csv" > /dev/null
check "the last sensor's track: 15 poses" test "$(tail -n +2 "$work/sensor31.csv" | wc -l)" -eq 15
check "the last sensor lies 1575 mm along the straight instrument (within 10 mm)" $py -c "
import csv, sys
rows = list(csv.DictReader(open('$work/sensor31.csv')))
sys.exit(0 if all(abs(float(r['x']) - 1575) < 10 for r in rows) else 1)"

# A 20 s insertion's base as PlusServer would record it from an optical tracker, 10 frames MISSING.
"$flexnav" simulate --seconds 20 --noise none --seed 4 --out "$work/ins" > /dev/null
$py - "$work/ins/base.csv" "$work/base.igs.mha" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
out = open(sys.argv[2], "w")
out.write("ObjectType = Image\nNDims = 3\nBinaryData = True\nCompressedData = False\nDimSize = 0 0 %d\n"
          "ElementType = MET_UCHAR\nKinds = domain domain list\nUltrasoundImageOrientation = MF\n" % len(rows))
for n, r in enumerate(rows):
    w, x, y, z = (float(r[k]) for k in ("qw", "qx", "qy", "qz"))
    m = [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), float(r["x"]),
         2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), float(r["y"]),
         2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), float(r["z"]), 0, 0, 0, 1]
    f = "Seq_Frame%04d_" % n
    out.write(f + "FrameNumber = %d\n" % n)
    out.write(f + "BaseToTrackerTransform = " + " ".join("%.9g" % v for v in m) + "\n")
    out.write(f + "BaseToTrackerTransformStatus = %s\n" % ("MISSING" if 500 <= n < 510 else "OK"))
    out.write(f + "Timestamp = %s\n" % r["t"])
out.write("ElementDataFile = LOCAL\n")
PY
"$flexnav" import-mha "$work/base.igs.mha" --transform BaseToTracker --out "$work/base_plus.csv" > "$work/import.log"
check "import: the 10 MISSING of 2001 frames left out and said so" grep -q "(1991 poses; 10 frames left out, their status not OK)" "$work/import.log"
cp "$work/ins/base.csv" "$work/base.csv"
for base in base base_plus; do
  "$flexnav" shape --instrument "$work/ins/instrument.json" --imu "$work/ins/imu.csv" --base "$work/$base.csv" \
    --truth "$work/ins/truth_centreline.csv" --every-ms 500 --out "$work/shape_$base.csv" > "$work/shape_$base.log"
done
rms=$(sed -n 's/.*: rms \([0-9.]*\) mm.*/\1/p' "$work/shape_base.log")
rms_plus=$(sed -n 's/.*: rms \([0-9.]*\) mm.*/\1/p' "$work/shape_base_plus.log")
check "the shape with the imported base is the shape with the simulator's ($rms_plus against $rms mm rms)" \
  $py -c "import sys; sys.exit(0 if abs(float('$rms_plus') - float('$rms')) < 0.05 and float('$rms') < 5 else 1)"

echo "ObjectType = Image" > "$work/cut.mha"
expect_error "a cut file" "no DimSize line" import-mha "$work/cut.mha"
expect_error "not a MetaImage" "not a 'Name = value' line" import-mha "$rec"
expect_error "an unknown transform" "no ProbeToTrackerTransform; it has" import-mha "$work/poses.seq.mha" --transform ProbeToTracker --out "$work/never.csv"
expect_error "--transform without --out" "--out CSV is needed" import-mha "$work/poses.seq.mha" --transform BaseToTracker
expect_error "replay with both exports" "excludes" replay "$rec" --export-csv "$work/never.csv" --export-mha "$work/never.mha"
expect_error "replay with no export" "give --export-csv FILE or --export-mha FILE" replay "$rec"
expect_error "export over the recording itself" "is also this run's input" replay "$rec" --export-mha "$rec"
check "bad runs wrote nothing" test ! -e "$work/never.csv" -a ! -e "$work/never.mha"

midline="$resources/anatomy/EdinGCA_3D_00090/large_intestine_path.json"
"$flexnav" plan "$midline" --spacing-mm 10 --out "$work/plan.mrk.json" > "$work/plan.log"
check "plan: the midline as a Slicer curve every 10 mm (141 points, 1358 mm: chords of the 1 mm midline)" grep -q "141 points, 1358 mm long" "$work/plan.log"
check "plan: one Curve markup in LPS, every point defined" json_ok "$work/plan.mrk.json" \
  "j['markups'][0]['type'] == 'Curve' and j['markups'][0]['coordinateSystem'] == 'LPS' and len(j['markups'][0]['controlPoints']) == 141 and all(p['positionStatus'] == 'defined' for p in j['markups'][0]['controlPoints'])"
"$flexnav" plan "$work/plan.mrk.json" --out "$work/plan.csv" > "$work/back.log"
check "plan: the curve read back, as CSV" grep -q "141 points, 1358 mm long" "$work/back.log"
check "plan: the CSV's first point is the midline's" $py -c "
import csv, json, sys
first = next(csv.DictReader(open('$work/plan.csv')))
m = json.load(open('$midline'))['points'][0]
sys.exit(0 if all(abs(float(first[k]) - v) < 1e-3 for k, v in zip('xyz', m)) else 1)"
echo '{"markups": [{"type": "Fiducial", "controlPoints": [{"position": [0, 0, 0]}, {"position": [1, 0, 0]}]}]}' > "$work/fid.mrk.json"
expect_error "plan of a fiducial markup" "the markup is a Fiducial, not a Curve" plan "$work/fid.mrk.json" --out "$work/never.json"
expect_error "plan over its input" "is also this run's input" plan "$work/plan.csv" --out "$work/plan.csv"
expect_error "a negative spacing" "--spacing-mm" plan "$midline" --spacing-mm -1 --out "$work/never.json"
check "bad plan runs wrote nothing" test ! -e "$work/never.json"
finish "interoperability"
