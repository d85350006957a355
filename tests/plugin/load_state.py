"""Opens a ParaView state (.pvsm) as File > Load State does, the plugin loaded first, and saves its
view as a picture: the state the scene script saved must show the same scene.

    pvpython load_state.py PLUGIN STATE.pvsm PICTURE.png WIDTH HEIGHT
"""
import os
import sys

from paraview.simple import GetRenderViews, LoadPlugin, LoadState, SaveScreenshot

plugin, state, picture, width, height = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
LoadPlugin(plugin, remote=False, ns=globals())
LoadState(state)
views = GetRenderViews()
if len(views) != 1:
    sys.exit("load_state.py: %s has %d render views, not 1" % (state, len(views)))
views[0].ViewSize = [width, height]  # as the GUI's view frame sizes it: the text keeps its size
views[0].StillRender()  # not simple's Render: its first call resets the camera the state holds
SaveScreenshot(picture, views[0], ImageResolution=[width, height])
print("wrote %s" % picture)
sys.stdout.flush()
os._exit(0)  # as the scene script: pvpython's GLX teardown under Xvfb can fail after the work
