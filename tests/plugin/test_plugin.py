"""Loads the built FlexNav plugin into real ParaView (pvpython) and checks its proxies work:
the centreline tube carries the right arc length, the mesh reader reads the colon, and a view
with both renders to a non-trivial picture."""
import os
import sys
import tempfile

from paraview import servermanager as sm
from paraview.simple import (CreateRenderView, Delete, LoadPlugin, PolyLineSource, ResetCamera,
                             SaveScreenshot, Show)

plugin_path, resources = sys.argv[1], sys.argv[2]
LoadPlugin(plugin_path, remote=False, ns=globals())

failures = []


def check(name, condition):
    print(("ok   " if condition else "FAIL ") + name)
    if not condition:
        failures.append(name)


line = PolyLineSource(Points=[0, 0, 0, 100, 0, 0, 100, 50, 0])  # 150 mm long
tube = FlexNavCenterlineTube(Input=line, Radius=4.0, NumberOfSides=12)  # noqa: F821 (from the plugin)
tube.UpdatePipeline()
data = sm.Fetch(tube)
arc = data.GetPointData().GetArray("ArcLength")
check("tube has an ArcLength array", arc is not None)
low, high = arc.GetRange()
check("arc length runs 0..150 mm (got %g..%g)" % (low, high), abs(low) < 1e-9 and abs(high - 150.0) < 1e-6)
bounds = data.GetBounds()
check("tube radius is 4 mm (z extent %g)" % (bounds[5] - bounds[4]), abs((bounds[5] - bounds[4]) - 8.0) < 0.1)

mesh = FlexNavMeshReader(FileName=os.path.join(resources, "anatomy/EdinGCA_3D_00090/large_intestine_20k.stl"))  # noqa: F821
mesh.UpdatePipeline()
colon = sm.Fetch(mesh)
check("mesh reader reads 20000 triangles (got %d)" % colon.GetNumberOfCells(), colon.GetNumberOfCells() == 20000)

view = CreateRenderView()
Show(mesh, view)
Show(tube, view)
ResetCamera(view)
picture = os.path.join(tempfile.mkdtemp(), "plugin.png")
SaveScreenshot(picture, view, ImageResolution=[400, 300])
size = os.path.getsize(picture) if os.path.exists(picture) else 0
check("rendered a picture (%d bytes)" % size, size > 5000)

Delete(view)
del view
print("all plugin checks passed" if not failures else "%d plugin check(s) failed" % len(failures))
sys.stdout.flush()
# pvpython's own teardown of the GLX context under Xvfb can fail after all work is done; the
# verdict is ours, so leave without it.
os._exit(1 if failures else 0)
