"""Loads the built FlexNav plugin into real ParaView (pvpython) and checks its proxies work:
the centreline tube carries the right arc length (and an empty input gives an empty tube), the
mesh reader reads the colon, a view with both renders to a non-trivial picture, the recording
reader offers a recording's shapes as time steps (also as File > Open creates it, with its
defaults), the transform filter places data by a registration file, and the device source shows
the live shape of a virtual device on a pseudo-terminal."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

from paraview import servermanager as sm
from paraview.modules.vtkRemotingClientServerStream import vtkClientServerStream
from paraview.simple import (CreateRenderView, Delete, GetSources, LoadPlugin, OpenDataFile, PolyLineSource, Render,
                             ResetCamera, SaveScreenshot, Show, STLReader)

plugin_path, resources, flexnav, pose_sender = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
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

# The CT-derived meshes (colon at two resolutions, body surface): FlexNav's reader gives the counts
# VTK's own STL reader gives.
for name, triangles in (("large_intestine_20k.stl", 20000), ("large_intestine_100k.stl", 97154), ("body.stl", 19998)):
    path = os.path.join(resources, "anatomy/EdinGCA_3D_00090", name)
    mesh = FlexNavMeshReader(FileName=path)  # noqa: F821
    mesh.UpdatePipeline()
    ours = sm.Fetch(mesh)
    check("mesh reader reads %s's %d triangles (got %d)" % (name, triangles, ours.GetNumberOfCells()),
          ours.GetNumberOfCells() == triangles)
    vtk_stl = STLReader(FileNames=[path])
    vtk_stl.UpdatePipeline()
    theirs = sm.Fetch(vtk_stl)
    check("mesh reader: %s's points and triangles as VTK's own STL reader gives them (%d/%d against %d/%d)"
          % (name, ours.GetNumberOfPoints(), ours.GetNumberOfCells(), theirs.GetNumberOfPoints(), theirs.GetNumberOfCells()),
          ours.GetNumberOfPoints() == theirs.GetNumberOfPoints() and ours.GetNumberOfCells() == theirs.GetNumberOfCells())

# The committed sample recording: 1.5 s of the virtual device (32 sensors at 100 Hz) recorded
# with the demo instrument; one shape every 100 ms from its first frame, no cradle (the virtual
# device's sensors rock from the start).
recording = os.path.join(resources, "recordings/virtual_colonoscope_1.5s.fnrec")
# FileName last: setting it reads the recording, with the properties set so far.
replay = FlexNavRecordingReader(SecondsStraightInCradle=0, MillisecondsBetweenShapes=100, FileName=recording)  # noqa: F821
replay.UpdatePipelineInformation()
steps = list(replay.TimestepValues)
check("recording reader: 15 time steps 0.0 .. 1.4 s (got %d, %s .. %s)" % (len(steps), steps[:1], steps[-1:]),
      len(steps) == 15 and abs(steps[0]) < 1e-9 and abs(steps[-1] - 1.4) < 1e-6)
replay.UpdatePipeline(0.72)
shape = sm.Fetch(replay)
check("recording reader: 161 centreline points + 32 sensors (got %d)" % shape.GetNumberOfPoints(),
      shape.GetNumberOfPoints() == 161 + 32 and shape.GetNumberOfLines() == 1 and shape.GetNumberOfVerts() == 32)
shown_t = shape.GetFieldData().GetArray("TimeSeconds").GetValue(0)
check("recording reader: the nearest shape to t = 0.72 s is t = 0.7 s (got %g)" % shown_t, abs(shown_t - 0.7) < 1e-6)
sequence = shape.GetFieldData().GetArray("Sequence").GetValue(0)
check("recording reader: that shape is frame 70's, as the live source reports it (got %g)" % sequence, sequence == 70)
arc = shape.GetPointData().GetArray("ArcLength").GetRange()
check("recording reader: ArcLength 0 .. 1600 mm (got %g .. %g)" % arc, abs(arc[0]) < 1e-9 and abs(arc[1] - 1600) < 1e-6)
frames = shape.GetFieldData().GetArray("Frames").GetValue(0)
check("recording reader: 150 frames counted (got %g)" % frames, frames == 150)


def check_quality(source, data):
    """The shape's quality as field data, consistent with its per-point Sigma_mm (the tip's is the shape's)."""
    fields = data.GetFieldData()
    trusted, tip, doubts = (fields.GetAbstractArray(n) for n in ("ShapeTrusted", "ShapeTipSigma_mm", "ShapeDoubts"))
    sigma = data.GetPointData().GetArray("Sigma_mm")
    check("%s: ShapeTrusted, ShapeTipSigma_mm, ShapeDoubts and Sigma_mm are there" % source,
          None not in (trusted, tip, doubts, sigma) and doubts.GetClassName() == "vtkStringArray")
    if sigma is None or tip is None or trusted is None:
        return
    line = [sigma.GetValue(i) for i in range(161)]
    check("%s: Sigma_mm grows from the base (%g) to the tip (%g), the shape's tip sigma (%g)"
          % (source, line[0], line[-1], tip.GetValue(0)),
          0 <= line[0] <= line[-1] and all(b >= a - 1e-9 for a, b in zip(line, line[1:])) and line[-1] == tip.GetValue(0))
    why = doubts.GetValue(0)
    check("%s: trusted (%d) exactly when nothing is doubted ('%s') and the tip is within 5 mm (%g)"
          % (source, trusted.GetValue(0), why, tip.GetValue(0)),
          trusted.GetValue(0) == (1 if why == "" and tip.GetValue(0) <= 5.0 else 0))


check_quality("recording reader", shape)

broken = FlexNavRecordingReader(FileName=os.path.join(resources, "instruments/demo_colonoscope.json"))  # noqa: F821
broken.UpdatePipeline()
check("recording reader: a file that is no recording gives an empty output",
      sm.Fetch(broken).GetNumberOfPoints() == 0)

# File > Open: ParaView picks the reader by extension and fills its file property, then the
# defaults apply (a 3 s cradle, which the sample, moving from its first frame, goes without once
# it is seen to move, 0.5 s in).
opened = OpenDataFile(recording)
check("File > Open on a .fnrec makes a FlexNav recording reader (got %s)" % opened.GetXMLName(),
      opened.GetXMLName() == "FlexNavRecordingReader")
check("File > Open fills FileName, not another file property (got %s)" % opened.FileName, opened.FileName == recording)
opened.UpdatePipelineInformation()
opened_steps = list(opened.TimestepValues)
check("File > Open: with the defaults, 10 time steps 0.5 .. 1.4 s (got %d, %s .. %s)" % (len(opened_steps), opened_steps[:1], opened_steps[-1:]),
      len(opened_steps) == 10 and abs(opened_steps[0] - 0.5) < 1e-6 and abs(opened_steps[-1] - 1.4) < 1e-6)

# File > Open on the other FlexNav files: the organ mesh and the planned path.
for name, reader, count in (("large_intestine_20k.stl", "FlexNavMeshReader", 20000),
                            ("large_intestine_path.json", "FlexNavPlanReader", 1)):
    path = os.path.join(resources, "anatomy/EdinGCA_3D_00090", name)
    made = OpenDataFile(path)
    made.UpdatePipeline()
    cells = sm.Fetch(made).GetNumberOfCells()
    check("File > Open on %s makes a %s with %d cells (got %s, %d)" % (name, reader, count, made.GetXMLName(), cells),
          made.GetXMLName() == reader and cells == count)

# A plan by any name: the plan reader claims every .json and .csv and then looks inside, so File >
# Open (the reader factory, which OpenDataFile asks too) offers it for plans only.
plans = tempfile.mkdtemp()
plan_files = {"midline.json": None, "curve.mrk.json": None, "plan.csv": "x,y,z\n0,0,0\n100,0,0\n100,50,0\n",
              "table.csv": "time,value\n0,1\n1,2\n", "settings.json": '{"points": "none"}'}
shutil.copy(os.path.join(resources, "anatomy/EdinGCA_3D_00090/large_intestine_path.json"), os.path.join(plans, "midline.json"))
plan_files["curve.mrk.json"] = json.dumps({"markups": [{"type": "Curve", "controlPoints": [
    {"position": [0, 0, 0]}, {"position": [10, 0, 0]}, {"position": [10, 5, 0]}]}]})
for name, text in plan_files.items():
    if text is not None:
        with open(os.path.join(plans, name), "w") as f:
            f.write(text)


def readers_for(name):
    """The readers File > Open offers for a file (more than one: it asks which)."""
    factory = sm.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    found = factory.GetReaders(os.path.join(plans, name), sm.ActiveConnection.Session)
    return [found.GetString(i) for i in range(1, found.GetLength(), 3)]


for name, points in (("midline.json", 1375), ("curve.mrk.json", 3)):
    made = OpenDataFile(os.path.join(plans, name))
    made.UpdatePipeline()
    count = sm.Fetch(made).GetNumberOfPoints()
    check("File > Open on %s: the plan reader alone is offered (%s), %d points (got %s, %d)"
          % (name, readers_for(name), points, made.GetXMLName(), count),
          readers_for(name) == ["FlexNavPlanReader"] and made.GetXMLName() == "FlexNavPlanReader" and count == points)
check("File > Open on a JSON that is no plan: no reader offered (got %s)" % readers_for("settings.json"),
      readers_for("settings.json") == [])
check("File > Open on an x,y,z CSV: the plan reader among those offered (got %s)" % readers_for("plan.csv"),
      "FlexNavPlanReader" in readers_for("plan.csv"))
table = OpenDataFile(os.path.join(plans, "table.csv"))
check("File > Open on another CSV: not the plan reader (offered %s), ParaView's CSV reader opens it (got %s)"
      % (readers_for("table.csv"), table.GetXMLName()),
      "FlexNavPlanReader" not in readers_for("table.csv") and table.GetXMLName() == "CSVReader")

# A recording made with its registration (record --transform) opens in the model's frame.
placed_file = os.path.join(tempfile.mkdtemp(), "placed.fnrec")
shift_file = os.path.join(os.path.dirname(placed_file), "I2M.json")
with open(shift_file, "w") as f:
    json.dump({"name": "InstrumentToModel", "matrix": [[1, 0, 0, 100], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, f)
subprocess.run([flexnav, "record", "--device", "replay:%s?speed=0" % recording, "--transform", shift_file,
                "--instrument", os.path.join(resources, "instruments/demo_colonoscope.json"), "--out", placed_file],
               check=True, capture_output=True)
plain = FlexNavRecordingReader(SecondsStraightInCradle=0, FileName=recording)  # noqa: F821
placed_reader = FlexNavRecordingReader(SecondsStraightInCradle=0, FileName=placed_file)  # noqa: F821
plain.UpdatePipeline(0.7)
placed_reader.UpdatePipeline(0.7)
dx = sm.Fetch(placed_reader).GetBounds()[0] - sm.Fetch(plain).GetBounds()[0]
check("recording reader: the stored InstrumentToModel moves the shape 100 mm in x (got %g)" % dx, abs(dx - 100) < 1e-6)
placements = [(r.GetPropertyValue("PlacedInModel"), r.GetPropertyValue("PlacedInModelBy")) for r in (placed_reader, plain)]
check("recording reader: its read-only PlacedInModel, PlacedInModelBy say it is placed by InstrumentToModel, the plain "
      "one not (got %s)" % placements, placements == [(1, "InstrumentToModel"), (0, "")])

# The tube of a recording's shape: its 32 sensors as beads (spheres of 162 points) on the tube,
# each bead carrying its sensor's arc.
beaded = FlexNavCenterlineTube(Input=plain)  # noqa: F821
bare = FlexNavCenterlineTube(Input=plain, BeadScale=0)  # noqa: F821
beaded.UpdatePipeline(0.7)
bare.UpdatePipeline(0.7)
with_beads, without = sm.Fetch(beaded), sm.Fetch(bare)
added = with_beads.GetNumberOfPoints() - without.GetNumberOfPoints()
check("tube: 32 sensor beads of 162 points each (got %d more points)" % added, added == 32 * 162)
shape = sm.Fetch(plain)
last_sensor_arc = shape.GetPointData().GetArray("ArcLength").GetValue(shape.GetNumberOfPoints() - 1)
bead_arcs = with_beads.GetPointData().GetArray("ArcLength")
last_bead = [bead_arcs.GetValue(with_beads.GetNumberOfPoints() - 1 - k) for k in range(162)]
check("tube: the last bead carries the last sensor's arc, %g mm (got %g..%g)" % (last_sensor_arc, min(last_bead), max(last_bead)),
      last_sensor_arc > 1500 and max(abs(a - last_sensor_arc) for a in last_bead) < 1e-6)

empty_tube = FlexNavCenterlineTube(Input=broken)  # noqa: F821
empty_tube.UpdatePipeline()
check("tube of an empty input is empty, not an error", sm.Fetch(empty_tube).GetNumberOfPoints() == 0)

# The transform filter with a file as `flexnav register` writes it: 90 deg about z, then +100 mm in x.
transform_file = os.path.join(tempfile.mkdtemp(), "InstrumentToModel.json")
with open(transform_file, "w") as f:
    json.dump({"name": "InstrumentToModel", "matrix": [[0, -1, 0, 100], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, f)
placed = FlexNavTransform(Input=line, TransformFile=transform_file)  # noqa: F821
placed.UpdatePipeline()
moved = sm.Fetch(placed).GetPoint(2)  # (100, 50, 0) -> (100 - 50, 100, 0)
check("transform: (100, 50, 0) goes to (50, 100, 0) (got %s)" % (moved,),
      max(abs(a - b) for a, b in zip(moved, (50, 100, 0))) < 1e-9)
placed.Invert = 1
placed.UpdatePipeline()
back = sm.Fetch(placed).GetPoint(2)  # the inverse: (100, 50, 0) -> (50, 0, 0)
check("transform: inverted, (100, 50, 0) goes to (50, 0, 0) (got %s)" % (back,),
      max(abs(a - b) for a, b in zip(back, (50, 0, 0))) < 1e-9)
unusable = FlexNavTransform(Input=line, TransformFile=recording)  # noqa: F821
unusable.UpdatePipeline()
check("transform: a file that is no transform gives an empty output", sm.Fetch(unusable).GetNumberOfPoints() == 0)

# The plan: the colon midline as FlexNav's JSON, and an L-shaped plan as CSV against an instrument
# whose answers are known (tests/core/geometry/test_plan_progress.cpp measures the same).
midline = FlexNavPlanReader(FileName=os.path.join(resources, "anatomy/EdinGCA_3D_00090/large_intestine_path.json"))  # noqa: F821
midline.UpdatePipeline()
midline_data = sm.Fetch(midline)
check("plan reader: the colon midline's 1375 points in one polyline (got %d)" % midline_data.GetNumberOfPoints(),
      midline_data.GetNumberOfPoints() == 1375 and midline_data.GetNumberOfLines() == 1)
plan_file = os.path.join(tempfile.mkdtemp(), "plan.csv")
with open(plan_file, "w") as f:
    f.write("x,y,z\n0,0,0\n100,0,0\n100,50,0\n")
plan = FlexNavPlanReader(FileName=plan_file)  # noqa: F821
scope = PolyLineSource(Points=[10, 3, 0, 60, -3, 0, 96, 20, 0])
against = FlexNavPlanDistance(Input=scope, Plan=plan)  # noqa: F821
against.UpdatePipeline()
measured = sm.Fetch(against)
field = measured.GetFieldData()
figures = [field.GetArray(n).GetValue(0) for n in ("TipDistanceToPlan", "TipPlanArc", "PlanRemaining", "PlanLength")]
check("plan distance: tip 4 mm off the plan, 120 mm along it, 30 of 150 mm to go (got %s)" % figures,
      max(abs(a - b) for a, b in zip(figures, (4, 120, 30, 150))) < 1e-9)
first = measured.GetPointData().GetArray("DistanceToPlan").GetValue(0)
check("plan distance: the first point is 3 mm off (got %g)" % first, abs(first - 3) < 1e-9)

# The device source on a virtual device (its --link gives the pty a fixed name).
scratch = tempfile.mkdtemp()
link = os.path.join(scratch, "ttyFLEX")


def start_virtual_device(seconds=3):
    """The virtual device (`seconds` of 32 sensors at 200 Hz) at `link`, once its pty is there."""
    started = subprocess.Popen([flexnav, "simulate", "--stream", "pty", "--noise", "none", "--sensors", "32", "--rate", "200",
                                "--seconds", str(seconds), "--link", link], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    for _ in range(200):
        if os.path.exists(link):
            break
        time.sleep(0.05)
    return started


def first_point_within(source, seconds):
    """The source's first point once it has one (a loaded machine may take a while to stream), else None."""
    deadline = time.time() + seconds
    while True:
        source.UpdatePipeline()
        data = sm.Fetch(source)
        if data.GetNumberOfPoints() > 0:
            return data.GetPoint(0)
        if time.time() > deadline:
            return None
        time.sleep(0.05)


device = start_virtual_device()
live = FlexNavDeviceSource(Device=link, InstrumentFile=os.path.join(resources, "instruments/demo_colonoscope.json"),  # noqa: F821
                           SecondsStraightInCradle=0, Reconnect=0)
sequences = []
for _ in range(10):
    time.sleep(0.1)
    live.UpdatePipeline()  # a plain update shows the newest state (no Refresh needed)
    data = sm.Fetch(live)
    sequences.append(data.GetFieldData().GetArray("Sequence").GetValue(0))
check("device source: the live shape has 161 + 32 points (got %d)" % data.GetNumberOfPoints(),
      data.GetNumberOfPoints() == 161 + 32)
check("device source: newer frames on every update (sequences %s)" % sequences[:4],
      all(b > a for a, b in zip(sequences, sequences[1:])) and sequences[-1] > 0)
check_quality("device source", data)
device.wait()
sent = json.loads(device.stderr.read().decode().strip().splitlines()[-1])["frames_sent"]
for _ in range(20):  # the last frames, once the device has ended
    live.SMProxy.InvokeCommand("Refresh")
    live.UpdatePipeline()
    if sm.Fetch(live).GetFieldData().GetArray("Frames").GetValue(0) == sent:
        break
    time.sleep(0.1)
got = sm.Fetch(live).GetFieldData().GetArray("Frames").GetValue(0)
check("device source: every frame sent was decoded (%g of %d)" % (got, sent), got == sent == 600)
Delete(live)
del live

# The device source with its base tracked over OpenIGTLink (BaseAddress): a tracker's server made
# with the OpenIGTLink library sends BaseToTracker from the origin along x at 20 mm/s. The source
# starts without it (its base fixed at the instrument's pose, the origin), then BaseAddress is set
# on the running source: it reconnects and its base takes the tracker's pose.
tracker = subprocess.Popen([pose_sender, "--speed", "20", "--seconds", "10"], stdout=subprocess.PIPE)
port = int(tracker.stdout.readline().decode().split()[1])
tracker_started = time.time()  # a little after the tracker's own start: its poses run ahead of this clock
device = start_virtual_device(seconds=5)
tracked = FlexNavDeviceSource(Device=link, InstrumentFile=os.path.join(resources, "instruments/demo_colonoscope.json"),  # noqa: F821
                              SecondsStraightInCradle=0, Reconnect=0)
fixed = first_point_within(tracked, 5.0)
check("device source without BaseAddress: the base at the instrument's pose, the origin (at %s)" % (fixed,),
      fixed is not None and max(abs(c) for c in fixed) < 1e-6)
time.sleep(0.5)
tracked.BaseAddress = "127.0.0.1:%d:BaseToTracker" % port
# Once the first shape is out, half a second for the tracker's first pose, then two readings 1 s apart.
shaped = first_point_within(tracked, 5.0) is not None
time.sleep(0.5)
bases = [first_point_within(tracked, 1.0) if shaped else None]
expected_x = 20.0 * (time.time() - tracker_started)
reconnects = sm.Fetch(tracked).GetFieldData().GetArray("Reconnects").GetValue(0)
check("device source: BaseAddress set while running reconnects (Reconnects %g)" % reconnects, reconnects == 1)
check("device source: then its base takes the tracker's pose, x = %.1f mm (at %s)" % (expected_x, bases[0]),
      bases[0] is not None and abs(bases[0][0] - expected_x) < 5.0 and expected_x > 15.0)
time.sleep(1.0)
bases.append(first_point_within(tracked, 1.0) if bases[0] else None)
moved = bases[1][0] - bases[0][0] if bases[1] else float("nan")
check("device source with BaseAddress: the base follows the tracker, 20 mm in 1 s (moved %.1f mm, at %s)" % (moved, bases[1]),
      bases[1] is not None and 15 < moved < 25 and abs(bases[1][1]) < 1e-3 and abs(bases[1][2]) < 1e-3)
device.wait()
tracker.wait()
Delete(tracked)
del tracked

# A recording played back as the device (replay:FILE) brings its own instrument and calibration:
# the sample recorded again with a chain calibration (of the simulated calibration tumble) in it.
own_dir = tempfile.mkdtemp()
demo_instrument = os.path.join(resources, "instruments/demo_colonoscope.json")
chain_file, own_recording = os.path.join(own_dir, "chain.json"), os.path.join(own_dir, "own.fnrec")
for command in (["simulate", "--scenario", "calibration", "--seconds", "40", "--seed", "5", "--out", os.path.join(own_dir, "cal")],
                ["calibrate", "--chain", "--input", os.path.join(own_dir, "cal/imu.csv"), "--out", chain_file],
                ["record", "--device", "replay:%s?speed=0" % recording, "--instrument", demo_instrument,
                 "--calibration", chain_file, "--out", own_recording]):
    subprocess.run([flexnav] + command, check=True, capture_output=True)


def last_replayed_points(device, **files):
    """The points of the last shape (frame 149's) of `device` replayed at once, or [] when none comes."""
    source = FlexNavDeviceSource(Device=device, SecondsStraightInCradle=0, Reconnect=0, **files)  # noqa: F821
    points = []
    for _ in range(100):
        source.UpdatePipeline()
        data = sm.Fetch(source)
        sequence = data.GetFieldData().GetArray("Sequence")
        if sequence is not None and sequence.GetValue(0) == 149:
            points = [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]
            break
        time.sleep(0.05)
    Delete(source)
    return points


def largest_gap(a, b):
    return max(max(abs(p - q) for p, q in zip(u, v)) for u, v in zip(a, b)) if a and len(a) == len(b) else float("inf")


own_replay = "replay:%s?speed=0" % own_recording
with_files = last_replayed_points(own_replay, InstrumentFile=demo_instrument, CalibrationFile=chain_file)
without = last_replayed_points(own_replay)
instrument_only = last_replayed_points(own_replay, InstrumentFile=demo_instrument)
uncalibrated = last_replayed_points("replay:%s?speed=0" % recording, InstrumentFile=demo_instrument)
check("device source on replay:FILE with no files: the recording's instrument and calibration, the same %d points as "
      "with the files (got %d, %.3g mm apart)" % (len(with_files), len(without), largest_gap(with_files, without)),
      len(with_files) == 161 + 32 and largest_gap(with_files, without) < 1e-9)
check("device source on replay:FILE with only InstrumentFile: the recording's calibration (%.3g mm from the files'; "
      "%.0f mm from no calibration)" % (largest_gap(with_files, instrument_only), largest_gap(with_files, uncalibrated)),
      largest_gap(with_files, instrument_only) < 1e-9 and 1.0 < largest_gap(with_files, uncalibrated) < float("inf"))

def needs_update(source):
    """GetNeedsUpdate() of the source's VTK object, asked as the GUI asks it (a stream to the server)."""
    ask = vtkClientServerStream()
    ask.StreamFromString("Invoke stream(Invoke id(1) GetVTKObject uint32(%d)) GetNeedsUpdate" % source.SMProxy.GetGlobalID())
    session = source.SMProxy.GetSession()
    session.ExecuteStream(sm.vtkPVSession.DATA_SERVER_ROOT, ask, True)
    answer = [False]
    session.GetLastResult(sm.vtkPVSession.DATA_SERVER_ROOT).GetArgument(0, 0, answer)
    return answer[0]


def live_refresh(view):
    """What ParaView's GUI does every 100 ms (pqLiveSourceBehavior): every source with a LiveSource
    hint is asked GetNeedsUpdate(); one that answers yes is marked modified and the views that show
    it, and only those, are rendered."""
    for source in GetSources().values():
        hints = source.SMProxy.GetHints()
        if hints is None or hints.FindNestedElementByName("LiveSource") is None:
            continue
        if needs_update(source):
            source.SMProxy.MarkModified(source.SMProxy)
            if sm.GetRepresentation(source, view) is not None:
                Render(view)


# A view that shows the tube of a device source, not the source itself: the tube must follow the
# device as the GUI refreshes it (it once kept its first shape: only views showing the source were
# rendered).
live_view = CreateRenderView()
device = start_virtual_device(seconds=6)
unseen = FlexNavDeviceSource(Device=link, InstrumentFile=os.path.join(resources, "instruments/demo_colonoscope.json"),  # noqa: F821
                             SecondsStraightInCradle=0, Reconnect=0)
live_tube = FlexNavCenterlineTube(Input=unseen)  # noqa: F821
Show(live_tube, live_view)
tube_bounds = []
for _ in range(25):  # 2.5 s of the device's 6
    time.sleep(0.1)
    live_refresh(live_view)
    tube_bounds.append(tuple(round(b, 3) for b in live_tube.GetClientSideObject().GetOutputDataObject(0).GetBounds()))
shapes = len(set(b for b in tube_bounds if b[0] <= b[1]))
check("live tube, its device source not shown (%s): a new shape on most of 25 refreshes over 2.5 s (%d)"
      % ("shown" if sm.GetRepresentation(unseen, live_view) else "not shown", shapes),
      sm.GetRepresentation(unseen, live_view) is None and shapes >= 15)
device.wait()
Delete(live_view)
del live_view

nowhere = FlexNavDeviceSource(Device=os.path.join(scratch, "no-such-tty"),  # noqa: F821
                              InstrumentFile=os.path.join(resources, "instruments/demo_colonoscope.json"))
nowhere.UpdatePipeline()
check("device source: a bad address gives an empty output", sm.Fetch(nowhere).GetNumberOfPoints() == 0)

view = CreateRenderView()
Show(FlexNavMeshReader(FileName=os.path.join(resources, "anatomy/EdinGCA_3D_00090/large_intestine_20k.stl")), view)  # noqa: F821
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
