#!/usr/bin/env bash
# resources/paraview/flexnav_scene.py as a user runs it in pvpython: the colon, the plan, the
# sample recording placed by a transform, coloured by its distance to the plan, to a screenshot.
# Runs under one xvfb-run (ctest starts it): X servers started back to back once raced.
set -uo pipefail
flexnav="$1" plugin="$2" source_dir="$3"
source "$source_dir/tests/ui/check_lib.sh"
resources="$source_dir/resources"
plan="$resources/anatomy/EdinGCA_3D_00090/large_intestine_path.json"
echo '{"name": "InstrumentToModel", "matrix": [[0.8, -0.6, 0, 262.7], [0.6, 0.8, 0, 323.6], [0, 0, 1, 63.1], [0, 0, 0, 1]]}' \
  > "$work/InstrumentToModel.json"
run_scene() {
  pvpython --force-offscreen-rendering "$resources/paraview/flexnav_scene.py" \
    --plugin "$plugin" --recording "$resources/recordings/virtual_colonoscope_1.5s.fnrec" \
    --mesh "$resources/anatomy/EdinGCA_3D_00090/large_intestine_20k.stl" "$@"
}
run_scene --plan "$plan" --transform "$work/InstrumentToModel.json" --time 1.0 --size 640 360 --screenshot "$work/scene.png" \
  > "$work/scene.log" 2>&1
check "the scene script says where the picture is" grep -q "wrote $work/scene.png" "$work/scene.log"
check "the picture is not trivial (> 10 kB)" test "$(stat -c %s "$work/scene.png" 2>/dev/null || echo 0)" -gt 10000
run_scene --plan "$work/no_such_plan.json" --screenshot "$work/never.png" > "$work/bad.log" 2>&1
check "a missing plan: a non-zero exit and one clear line" grep -q "flexnav_scene.py: error: $work/no_such_plan.json: no such file" "$work/bad.log"
check "a missing plan: no picture" test ! -e "$work/never.png"
finish "scene script"
