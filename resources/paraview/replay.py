"""A procedure replay in batch: the FlexNav scene of resources/paraview/flexnav_scene.py rendered
at every time step of the recording to DIR/frame.NNNN.png (ParaView's SaveAnimation), in pvbatch
or pvpython; under mpirun, in parallel.

    pvbatch resources/paraview/replay.py --out DIR --plugin build/lib/FlexNav/FlexNav.so \\
        --recording REC.fnrec --mesh colon.stl [--body body.stl] [--plan plan.json] [--transform T.json]

`flexnav render` makes the same replay without ParaView, and a video.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import flexnav_scene  # noqa: E402 (beside this script)
from paraview.simple import GetAnimationScene, SaveAnimation  # noqa: E402


def main(argv):
    parser = argparse.ArgumentParser(description="The FlexNav scene at every time step of a recording, as PNGs")
    flexnav_scene.add_scene_arguments(parser)
    parser.add_argument("--out", required=True, help="folder for frame.NNNN.png")
    args = parser.parse_args(argv)
    if os.path.exists(args.out) and not os.path.isdir(args.out):
        sys.exit("replay.py: error: %s: is a file, not a folder" % args.out)
    flexnav_scene.check_inputs(args, "replay.py")
    view = flexnav_scene.build_scene(args, "replay.py")
    os.makedirs(args.out, exist_ok=True)
    steps = len(GetAnimationScene().TimeKeeper.TimestepValues)
    SaveAnimation(os.path.join(args.out, "frame.png"), view, ImageResolution=args.size)
    print("wrote %d frames to %s" % (steps, args.out))


if __name__ == "__main__":
    main(sys.argv[1:])
    sys.stdout.flush()
    if not flexnav_scene.in_parallel():
        os._exit(0)  # as flexnav_scene.py: pvpython's GLX teardown under Xvfb can fail after the work
