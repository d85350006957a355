"""A pvpython client against a pvserver (client_server_test.sh starts it): the plugin loaded on
the server (remote=True), the sample recording and the colon opened there, their data fetched
to the client with the counts a local run gives."""
import sys

from paraview import servermanager as sm
from paraview.simple import Connect, Disconnect, LoadPlugin

port, plugin_path, resources = int(sys.argv[1]), sys.argv[2], sys.argv[3]
failures = []


def check(name, condition):
    print(("ok   " if condition else "FAIL ") + name)
    if not condition:
        failures.append(name)


connection = Connect("localhost", port)
check("connected to pvserver on port %d" % port, connection is not None and sm.ActiveConnection.IsRemote())
LoadPlugin(plugin_path, remote=True, ns=globals())  # the server runs the readers

colon = FlexNavMeshReader(FileName=resources + "/anatomy/EdinGCA_3D_00090/large_intestine_20k.stl")  # noqa: F821
colon.UpdatePipeline()
mesh = sm.Fetch(colon)
check("the server read the colon: 10000 points, 20000 triangles (got %d, %d)"
      % (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()), (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()) == (10000, 20000))

recording = FlexNavRecordingReader(FileName=resources + "/recordings/virtual_colonoscope_1.5s.fnrec")  # noqa: F821
recording.UpdatePipelineInformation()
steps = list(recording.TimestepValues)
check("the server's recording reader: 10 time steps 0.5 .. 1.4 s (got %d)" % len(steps),
      len(steps) == 10 and abs(steps[0] - 0.5) < 1e-6 and abs(steps[-1] - 1.4) < 1e-6)
recording.UpdatePipeline(1.0)
tube = FlexNavCenterlineTube(Input=recording)  # noqa: F821
tube.UpdatePipeline(1.0)
shape = sm.Fetch(recording)
check("the shape at 1.0 s reaches the client: 161 centreline points + 32 sensors (got %d)" % shape.GetNumberOfPoints(),
      shape.GetNumberOfPoints() == 161 + 32)
check("the tube is made on the server (got %d points)" % sm.Fetch(tube).GetNumberOfPoints(),
      sm.Fetch(tube).GetNumberOfPoints() > 1000)
print("checks done: %d failed" % len(failures))  # told before Disconnect, which can stall on a loaded machine
sys.stdout.flush()
Disconnect()
sys.exit(1 if failures else 0)
