"""A live pipeline as a ParaView state: a FlexNav device source replaying a recording slowly, never
shown itself, and its tube, the only thing in the view. Saves a picture of it (the view's
background for tests/plugin/gui_screen.py) and the state, its view in a layout.

    pvpython live_state.py PLUGIN RECORDING.fnrec INSTRUMENT.json SPEED PICTURE.png STATE.pvsm
"""
import os
import sys

from paraview.simple import (AssignViewToLayout, CreateLayout, CreateRenderView, LoadPlugin, Render, SaveScreenshot,
                             SaveState, Show)

plugin, recording, instrument = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
speed, picture, state = sys.argv[4], sys.argv[5], sys.argv[6]
LoadPlugin(plugin, remote=False, ns=globals())
view = CreateRenderView()
AssignViewToLayout(view, CreateLayout("FlexNav live"))
view.ViewSize = [640, 360]
view.UseColorPaletteForBackground = 0
view.Background = [0.09, 0.10, 0.13]
view.OrientationAxesVisibility = 0
device = FlexNavDeviceSource(Device="replay:%s?speed=%s" % (recording, speed), InstrumentFile=instrument,  # noqa: F821
                             SecondsStraightInCradle=0)
Show(FlexNavCenterlineTube(Input=device), view)  # noqa: F821 (the device source itself is never shown)
# The scope lies along x, 1.6 m from its base: look at its distal half, where it moves most.
view.CameraFocalPoint = [1200, 0, 0]
view.CameraPosition = [1200, -1400, 0]
view.CameraViewUp = [0, 0, 1]
Render(view)
SaveScreenshot(picture, view, ImageResolution=[640, 360])
SaveState(state)
print("wrote %s" % state)
sys.stdout.flush()
os._exit(0)  # as the scene script: pvpython's GLX teardown under Xvfb can fail after the work
