#!/usr/bin/env bash
# The saved scene in the real ParaView GUI, as a user opens it: `paraview --state=scene.pvsm` with
# the plugin loaded at start. What the window shows is read off the X server's screen (Xvfb keeps
# it in a file, -fbdir): the scene's view must be there and look as pvpython draws the same state
# at the same size (a state whose view is in no layout opens to an empty frame, and fails). Then a
# live pipeline in the GUI: a device source that is never shown, only its tube, must keep moving.
# Starts its own X server (its screen file is the test's); skipped (77) without the `paraview` GUI.
#   FLEXNAV_DOCS_IMAGES=docs/images ctest -R paraview_gui_state   also writes docs/plugin.md's pictures.
set -uo pipefail
flexnav="$1" plugin="$2" source_dir="$3"
command -v paraview > /dev/null || { echo "paraview (the GUI) is not installed: skipped"; exit 77; }
if [ -z "${FLEXNAV_SCREEN_DIR:-}" ]; then
  screen_dir=$(mktemp -d)
  FLEXNAV_SCREEN_DIR="$screen_dir" xvfb-run -a -s "-screen 0 1280x800x24 -noreset -fbdir $screen_dir" bash "$0" "$@"
  rc=$?
  rm -rf "$screen_dir"
  exit $rc
fi
source "$source_dir/tests/ui/check_lib.sh"
resources="$source_dir/resources"
anatomy="$resources/anatomy/EdinGCA_3D_00090"
screen="$FLEXNAV_SCREEN_DIR/Xvfb_screen0"
gui_screen() { pvpython "$source_dir/tests/plugin/gui_screen.py" "$@"; }

# paraview ARGS... in the background (at most 2 minutes), as $gui; `close_gui` ends it (its
# temporary files, in $work, go with it).
open_gui() {
  TMPDIR="$work" timeout 120 paraview -d --plugin-search-paths="$(dirname "$plugin")" --plugins=FlexNav "$@" \
    > "$work/gui.log" 2>&1 &
  gui=$!
}
close_gui() { kill "$gui" 2> /dev/null; wait "$gui" 2> /dev/null; }

plan="$anatomy/large_intestine_path.json"
$py "$source_dir/tests/ui/entry_transform.py" "$plan" "$work/InstrumentToModel.json"
pvpython --force-offscreen-rendering "$resources/paraview/flexnav_scene.py" --plugin "$plugin" \
  --recording "$resources/recordings/virtual_colonoscope_1.5s.fnrec" --mesh "$anatomy/large_intestine_20k.stl" \
  --body "$anatomy/body.stl" --plan "$plan" --transform "$work/InstrumentToModel.json" --time 1.0 --size 640 360 \
  --screenshot "$work/scene.png" --state "$work/scene.pvsm" > "$work/scene.log" 2>&1
check "the scene script saved a state" test -s "$work/scene.pvsm"

open_gui --state="$work/scene.pvsm"
gui_screen grab "$screen" "$work/gui_scene.png" "$work/gui_view.png" --like "$work/scene.png" > "$work/grab.log"
check "paraview --state shows the scene's view ($(cat "$work/grab.log"))" grep -q "^view " "$work/grab.log"
close_gui
read -r width height < <(sed -n 's/^view \([0-9]*\)x\([0-9]*\) .*/\1 \2/p' "$work/grab.log")
pvpython --force-offscreen-rendering "$source_dir/tests/plugin/load_state.py" "$plugin" "$work/scene.pvsm" \
  "$work/pvpython_view.png" "${width:-640}" "${height:-360}" > "$work/state.log" 2>&1
check "the GUI's view shows as much scene as pvpython's picture of the state" \
  gui_screen scene_share "$work/gui_view.png" "$work/pvpython_view.png" --least 0.8
check "and looks as it does (the text is drawn a little differently)" \
  pvpython "$source_dir/tests/images/compare_png.py" "$work/pvpython_view.png" "$work/gui_view.png" --tolerance 40 --max-share 0.02

# The live pipeline: the sample recording replayed at a fifth of its speed (7.5 s) by a device
# source the view does not show, its tube the only thing in it; two looks 2 s apart.
pvpython --force-offscreen-rendering "$source_dir/tests/plugin/live_state.py" "$plugin" \
  "$resources/recordings/virtual_colonoscope_1.5s.fnrec" "$resources/instruments/demo_colonoscope.json" 0.2 \
  "$work/live.png" "$work/live.pvsm" > "$work/live.log" 2>&1
open_gui --state="$work/live.pvsm"
gui_screen grab "$screen" "$work/gui_live_1.png" "$work/gui_live_view_1.png" --like "$work/live.png" --still 0 --then 1 \
  > "$work/grab_live.log"
sleep 2
gui_screen grab "$screen" "$work/gui_live_2.png" "$work/gui_live_view_2.png" --like "$work/live.png" --still 0 \
  >> "$work/grab_live.log"
close_gui
check "the live state shows its view ($(head -1 "$work/grab_live.log"))" grep -q "^view " "$work/grab_live.log"
check "the tube of a device source that is not shown moves in the GUI" \
  gui_screen changed "$work/gui_live_view_1.png" "$work/gui_live_view_2.png" --least 0.002

# Help: File > Open on the sample recording, then the Properties panel's "?" (a QtTesting script).
open_gui --data="$resources/recordings/virtual_colonoscope_1.5s.fnrec" --test-script="$source_dir/tests/plugin/gui_help.xml"
gui_screen grab "$screen" "$work/gui_help.png" --then 4 > /dev/null
close_gui
check "the Properties panel's ? shows the recording reader's own help, its property table" \
  gui_screen colour "$work/gui_help.png" 154,205,50 --least 5000

if [ -n "${FLEXNAV_DOCS_IMAGES:-}" ]; then  # and File > Open on a recording, its properties not yet applied
  open_gui --data="$resources/recordings/virtual_colonoscope_1.5s.fnrec"
  gui_screen grab "$screen" "$work/gui_open.png" --then 3 > /dev/null
  close_gui
  for picture in scene:paraview_state live_2:paraview_live_tube open:paraview_open_recording help:paraview_help; do
    gui_screen for_docs "$work/gui_${picture%%:*}.png" "$FLEXNAV_DOCS_IMAGES/${picture#*:}.png"
  done
fi
finish "ParaView GUI"
