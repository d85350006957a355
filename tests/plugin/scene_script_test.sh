#!/usr/bin/env bash
# resources/paraview/flexnav_scene.py as a user runs it: the colon inside the body outline, the
# plan, the sample recording placed by a transform (its base at the anus, along the plan's start),
# coloured by its distance to the plan, to a screenshot and a ParaView state. The picture against
# the committed baseline, the state reopened, the same scene in `mpirun -np 2 pvbatch`, and every
# time step of it from resources/paraview/replay.py.
# Runs under one xvfb-run (ctest starts it): X servers started back to back once raced.
set -uo pipefail
flexnav="$1" plugin="$2" source_dir="$3"
source "$source_dir/tests/ui/check_lib.sh"
resources="$source_dir/resources"
anatomy="$resources/anatomy/EdinGCA_3D_00090"
images="$source_dir/tests/images"
plan="$anatomy/large_intestine_path.json"
# The base at the plan's start, along it, as a registration would place it.
$py "$source_dir/tests/ui/entry_transform.py" "$plan" "$work/InstrumentToModel.json"
scene_args=("$resources/paraview/flexnav_scene.py" --plugin "$plugin"
  --recording "$resources/recordings/virtual_colonoscope_1.5s.fnrec" --mesh "$anatomy/large_intestine_20k.stl"
  --body "$anatomy/body.stl" --plan "$plan" --transform "$work/InstrumentToModel.json" --time 1.0 --size 640 360)
compare() { pvpython "$images/compare_png.py" "$@" --tolerance 40 --max-share 0.003; }

pvpython --force-offscreen-rendering "${scene_args[@]}" --screenshot "$work/scene.png" --state "$work/scene.pvsm" \
  > "$work/scene.log" 2>&1
check "the scene script says where the picture is" grep -q "wrote $work/scene.png" "$work/scene.log"
check "and where the state is" grep -q "wrote $work/scene.pvsm" "$work/scene.log"
check "the scene looks as the baseline does" compare "$images/scene_sample_1s.png" "$work/scene.png"
pvpython --force-offscreen-rendering "$source_dir/tests/plugin/load_state.py" "$plugin" "$work/scene.pvsm" \
  "$work/state.png" 640 360 > "$work/state.log" 2>&1
check "the saved state reopens to the same picture" compare "$work/scene.png" "$work/state.png"

# The sample recorded with that registration (same name: the caption shows it) is drawn in the
# model already: without --transform the same picture; with it refused, as it would be placed
# twice; with --transform-again the transform filter passes it through, warning, to the same picture.
mkdir -p "$work/placed"
placed="$work/placed/virtual_colonoscope_1.5s.fnrec"
"$flexnav" record --device "replay:$resources/recordings/virtual_colonoscope_1.5s.fnrec?speed=0" \
  --instrument "$resources/instruments/demo_colonoscope.json" --transform "$work/InstrumentToModel.json" --out "$placed" \
  > /dev/null 2>&1
placed_args=("${scene_args[@]/*virtual_colonoscope_1.5s.fnrec/$placed}")
no_transform=()  # placed_args less --transform FILE
for ((i = 0; i < ${#placed_args[@]}; i++)); do
  if [ "${placed_args[i]}" = --transform ]; then i=$((i + 1)); else no_transform+=("${placed_args[i]}"); fi
done
pvpython --force-offscreen-rendering "${no_transform[@]}" --screenshot "$work/placed.png" > "$work/placed.log" 2>&1
check "a recording with its registration, no --transform: the scene's picture" compare "$work/scene.png" "$work/placed.png"
pvpython --force-offscreen-rendering "${placed_args[@]}" --screenshot "$work/twice.png" > "$work/twice.out" 2> "$work/twice.err"
check "and with --transform: refused, exit 2" test $? -eq 2
check "in one clear line" test "$(wc -l < "$work/twice.err")" -eq 1
check "saying why" grep -q "flexnav_scene.py: error: $placed carries its InstrumentToModel and is drawn in the model already: --transform $work/InstrumentToModel.json would place it twice" "$work/twice.err"
check "and no picture" test ! -e "$work/twice.png"
pvpython --force-offscreen-rendering "${placed_args[@]}" --transform-again --screenshot "$work/again.png" > "$work/again.log" 2>&1
check "--transform-again: the filter says it passes the input through" grep -q "would place it there a second time" "$work/again.log"
check "--transform-again: the scene's picture" compare "$work/scene.png" "$work/again.png"

mpirun --allow-run-as-root --oversubscribe -np 2 pvbatch --force-offscreen-rendering "${scene_args[@]}" \
  --screenshot "$work/parallel.png" > "$work/parallel.log" 2>&1
check "mpirun -np 2 pvbatch: exits 0" test $? -eq 0
check "mpirun -np 2 pvbatch: no error on any rank" bash -c "! grep -q -E 'ERR|Error' '$work/parallel.log'"
check "mpirun -np 2 pvbatch: the picture serial pvpython makes" compare "$work/scene.png" "$work/parallel.png"

replay_args=("${scene_args[@]/flexnav_scene.py/replay.py}")
pvbatch --force-offscreen-rendering "${replay_args[@]}" --out "$work/replay" > "$work/replay.log" 2>&1
check "replay.py in pvbatch: a frame per time step (10, 0.5 to 1.4 s)" test "$(ls "$work/replay" | grep -c '^frame\.[0-9]\{4\}\.png$')" -eq 10
check "replay.py: its frame at 1.0 s is the scene at 1.0 s" compare "$work/scene.png" "$work/replay/frame.0005.png"
pvbatch --force-offscreen-rendering "${replay_args[@]}" --out "$work/scene.png" > "$work/bad_replay.log" 2>&1
check "replay.py onto a file: one clear line" grep -q "replay.py: error: $work/scene.png: is a file, not a folder" "$work/bad_replay.log"

pvpython --force-offscreen-rendering "${scene_args[@]}" --plan "$work/no_such_plan.json" --screenshot "$work/never.png" \
  > "$work/bad.log" 2>&1
check "a missing plan: one clear line" grep -q "flexnav_scene.py: error: $work/no_such_plan.json: no such file" "$work/bad.log"
check "a missing plan: no picture" test ! -e "$work/never.png"
pvpython --force-offscreen-rendering "${scene_args[@]}" --state "$work/scene.txt" > "$work/bad_state.log" 2>&1
check "a state name without .pvsm: one clear line" grep -q "a ParaView state file ends in .pvsm" "$work/bad_state.log"
finish "scene script"
