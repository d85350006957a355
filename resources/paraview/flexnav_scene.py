"""The FlexNav scene in ParaView: the colon (translucent) inside a faint body outline, the planned
path, the instrument from a recording placed in the model by its InstrumentToModel transform, drawn
as a tube coloured by its distance to the plan, the sensors as beads, a legend in mm and the time.

    pvpython resources/paraview/flexnav_scene.py --plugin build/lib/FlexNav/FlexNav.so \
        --recording resources/recordings/virtual_colonoscope_1.5s.fnrec \
        --mesh resources/anatomy/EdinGCA_3D_00090/large_intestine_20k.stl \
        --body resources/anatomy/EdinGCA_3D_00090/body.stl \
        --plan resources/anatomy/EdinGCA_3D_00090/large_intestine_path.json \
        --transform InstrumentToModel.json --time 1.0 --screenshot scene.png --state scene.pvsm

`--transform` places a recording that carries no registration, as the sample (`flexnav info`:
has_instrument_to_model false), with an InstrumentToModel from `flexnav register` (the test writes
one along the plan: tests/ui/entry_transform.py). A recording made with its registration (`flexnav
record --transform`, or on a tracked base with its TrackerToModel) is drawn in the model already:
leave `--transform` out. Given one, the script refuses, as the transform would place it twice;
`--transform-again` applies it on top all the same.

`--state` saves the scene as a ParaView state, its view in a layout: File > Load State (or
`paraview --state=scene.pvsm`) opens it in the GUI (the plugin loaded first), with the time controls
scrubbing the recording; the state holds the files' absolute paths. The same runs in pvbatch, also in
parallel (`mpirun -np 2 pvbatch ...`: the FlexNav readers give their data to rank 0, the other
ranks hold empty pieces). resources/paraview/replay.py renders every time step to PNGs.
"""
import argparse
import os
import sys

from paraview import servermanager
from paraview.simple import (AnnotateTime, AssignViewToLayout, ColorBy, CreateLayout, CreateRenderView,
                             GetAnimationScene, GetColorTransferFunction, GetScalarBar, GetSources, LoadPlugin,
                             Render, RenameSource, ResetCamera, SaveScreenshot, SaveState, Show, Text)
from vtkmodules.vtkCommonDataModel import vtkBoundingBox

NEAR_ORGANS_MM = 30.0  # the scope's points this close to the organs' bounds count as inserted


def refuse_placing_twice(recording, args, program):
    """--transform on a recording that carries its registration would place it in the model twice."""
    if not args.transform or args.transform_again:
        return
    recording.UpdatePipelineInformation()
    if recording.GetPropertyValue("PlacedInModel"):
        sys.stderr.write("%s: error: %s carries its %s and is drawn in the model already: --transform %s would place it "
                         "twice (leave --transform out, or give --transform-again)\n"
                         % (program, args.recording, recording.GetPropertyValue("PlacedInModelBy"), args.transform))
        sys.stderr.flush()
        os._exit(2)  # as at the end: pvpython's own teardown of a view under Xvfb can fail


def build_scene(args, program="flexnav_scene.py"):
    LoadPlugin(args.plugin, remote=False, ns=globals())
    view = CreateRenderView()
    # A view in no layout loads into the GUI as an empty frame: the state must say where it goes.
    AssignViewToLayout(view, CreateLayout("FlexNav"))
    view.ViewSize = args.size
    view.UseColorPaletteForBackground = 0
    view.Background = [0.09, 0.10, 0.13]
    view.OrientationAxesVisibility = 0
    for path in args.body:
        body = Show(FlexNavMeshReader(FileName=path), view)  # noqa: F821 (from the plugin)
        body.DiffuseColor = [0.75, 0.78, 0.85]
        body.Opacity = 0.07  # seen through: the organs stay in view
    for path in args.mesh:
        organ = Show(FlexNavMeshReader(FileName=path), view)  # noqa: F821
        organ.DiffuseColor = [0.93, 0.62, 0.55]
        organ.Opacity = 0.25
    recording = FlexNavRecordingReader(FileName=args.recording)  # noqa: F821
    refuse_placing_twice(recording, args, program)
    instrument = FlexNavTransform(Input=recording, TransformFile=args.transform) if args.transform else recording  # noqa: F821
    colour_by = "ArcLength"
    if args.plan:
        plan = FlexNavPlanReader(FileName=args.plan)  # noqa: F821
        plan_display = Show(plan, view)
        ColorBy(plan_display, None)
        plan_display.DiffuseColor = [0.35, 0.9, 0.45]
        plan_display.LineWidth = 2.0
        instrument = FlexNavPlanDistance(Input=instrument, Plan=plan)  # noqa: F821
        colour_by = "DistanceToPlan"
    tube = Show(FlexNavCenterlineTube(Input=instrument), view)  # noqa: F821 (the sensors are beads on it)
    ColorBy(tube, ("POINTS", colour_by))
    colours = GetColorTransferFunction(colour_by)
    if colour_by == "DistanceToPlan":  # a fixed 0-30 mm: a scope inside the lumen is a few mm off, a loop tens
        colours.AutomaticRescaleRangeMode = "Never"
        colours.RescaleTransferFunction(0.0, 30.0)
    legend = GetScalarBar(colours, view)
    legend.Title = "distance to plan (mm)" if colour_by == "DistanceToPlan" else "arc (mm)"
    legend.ComponentTitle = ""
    legend.RangeLabelFormat = "%.0f"
    legend.LabelFormat = "%.0f"
    tube.SetScalarBarVisibility(view, True)
    caption = Show(Text(Text="FlexNav  %s" % os.path.basename(args.recording)), view)
    caption.FontSize = 14
    clock = Show(AnnotateTime(Format="t = {time:.2f} s"), view)  # follows the time controls
    clock.FontSize = 14
    clock.WindowLocation = "Upper Right Corner"
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = args.time
    view.ViewTime = args.time
    frame_organs_and_scope(view, args, instrument)
    name_pipeline(args)
    return view


def frame_organs_and_scope(view, args, instrument):
    """The camera in front (looking along +y, z up) fitting the organs and the scope's part inside or
    near them: the whole 1.6 m scope, most of it outside the body, leaves the colon small. Without
    an organ mesh it fits everything."""
    Render(view)  # pvpython's first render resets the camera: done before the camera is set
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraPosition = [0, -1, 0]
    view.CameraViewUp = [0, 0, 1]
    box = organs_and_inserted_scope(args, instrument)
    if box is None:
        ResetCamera(view)
        return
    bounds = [0.0] * 6
    box.GetBounds(bounds)
    view.SMProxy.ResetCamera(bounds)


def organs_and_inserted_scope(args, instrument):
    """The organ meshes' bounds (a vtkBoundingBox) with the instrument's points within NEAR_ORGANS_MM
    of them at the shown time; None without organ meshes."""
    box = vtkBoundingBox()
    for reader in GetSources().values():
        if reader.GetXMLName() == "FlexNavMeshReader" and reader.FileName in args.mesh:
            reader.UpdatePipeline()
            box.AddBounds(reader.GetDataInformation().GetBounds())
    if not box.IsValid():
        return None
    near = vtkBoundingBox(box)
    near.Inflate(NEAR_ORGANS_MM)
    instrument.UpdatePipeline(args.time)
    shape = servermanager.Fetch(instrument)
    for i in range(shape.GetNumberOfPoints()):
        if near.ContainsPoint(shape.GetPoint(i)):
            box.AddPoint(shape.GetPoint(i))
    return box


def name_pipeline(args):
    """Pipeline Browser names that say what each is (ParaView numbers them by type, and shows a
    filter of two inputs under both: FlexNavPlanDistance1 twice, beside FlexNavTransform1)."""
    for proxy in list(GetSources().values()):
        name = pipeline_name(proxy, args)
        if name:
            RenameSource(name, proxy)


def pipeline_name(proxy, args):
    kind = proxy.GetXMLName()
    if kind == "FlexNavMeshReader":
        return ("body outline " if proxy.FileName in args.body else "organ ") + os.path.basename(proxy.FileName)
    return {"FlexNavRecordingReader": "recording " + os.path.basename(args.recording),
            "FlexNavTransform": "scope placed by " + os.path.basename(args.transform),
            "FlexNavPlanReader": "plan " + os.path.basename(args.plan),
            "FlexNavPlanDistance": "scope distance to plan",
            "FlexNavCenterlineTube": "scope tube",
            "TextSource": "caption",
            "TimeToTextConvertorSource": "time"}.get(kind, "")


def add_scene_arguments(parser):
    parser.add_argument("--plugin", required=True, help="build/lib/FlexNav/FlexNav.so")
    parser.add_argument("--recording", required=True, help="a FlexNav recording (.fnrec)")
    parser.add_argument("--mesh", action="append", default=[], help="organ mesh (repeat for several)")
    parser.add_argument("--body", action="append", default=[], help="body surface mesh, a faint outline (repeatable)")
    parser.add_argument("--plan", default="", help="planned path: midline JSON, Slicer curve .mrk.json or x,y,z CSV")
    parser.add_argument("--transform", default="", help="InstrumentToModel JSON (flexnav register / frames) for a "
                        "recording that carries no registration; refused for one that does")
    parser.add_argument("--transform-again", action="store_true",
                        help="apply --transform even to a recording drawn in the model by its own registration")
    parser.add_argument("--time", type=float, default=1.0, help="the recording's time to show (s)")
    parser.add_argument("--size", type=int, nargs=2, default=[1280, 720], help="picture size")


def check_inputs(args, program):
    """Every input there; each then made absolute (a state opened from another folder finds them)."""
    for path in [args.plugin, args.recording] + args.mesh + args.body + [p for p in (args.plan, args.transform) if p]:
        if not os.path.exists(path):
            sys.exit("%s: error: %s: no such file" % (program, path))
    for name in ("plugin", "recording", "plan", "transform"):
        setattr(args, name, os.path.abspath(getattr(args, name)) if getattr(args, name) else "")
    args.mesh, args.body = [os.path.abspath(p) for p in args.mesh], [os.path.abspath(p) for p in args.body]


def main(argv):
    parser = argparse.ArgumentParser(description="The FlexNav scene in ParaView")
    add_scene_arguments(parser)
    parser.add_argument("--screenshot", default="", help="PNG to save; empty: leave the scene in the view")
    parser.add_argument("--state", default="", help="also save the scene as a ParaView state (.pvsm)")
    args = parser.parse_args(argv)
    if args.state and not args.state.endswith(".pvsm"):
        sys.exit("flexnav_scene.py: error: %s: a ParaView state file ends in .pvsm" % args.state)
    check_inputs(args, "flexnav_scene.py")
    view = build_scene(args)
    Render(view)
    if args.screenshot:
        SaveScreenshot(args.screenshot, view, ImageResolution=args.size)
        print("wrote %s" % args.screenshot)
    if args.state:
        SaveState(args.state)
        print("wrote %s" % args.state)


def in_parallel():
    """True under mpirun pvbatch, where every rank must leave through MPI's own ending."""
    return servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions() > 1


if __name__ == "__main__":
    main(sys.argv[1:])
    sys.stdout.flush()
    if not in_parallel():
        # pvpython's own teardown of the GLX context under Xvfb can fail after all work is done.
        os._exit(0)
