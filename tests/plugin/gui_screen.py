"""What the ParaView GUI shows, read off the X server's screen: Xvfb started with -fbdir DIR keeps
its screen in DIR/Xvfb_screen0 (an XWD image), which this reads while ParaView runs. Runs in
pvpython (numpy, VTK's PNG reader and writer).

    pvpython gui_screen.py grab SCREEN_XWD WINDOW.png [VIEW.png --like PICTURE.png] [--seconds 60]
        [--still 1] [--then 0]
  waits until the screen shows a render view (a box of PICTURE's background colour, its most
  common one; without --like, for a window over most of the screen), then --then seconds, then until the screen stays
  unchanged for --still seconds (0: not), and writes the window (the screen's non-black part) and
  the view; prints the view's size and place. No view within --seconds: the screen goes to
  WINDOW.png alone, exit 1.
    pvpython gui_screen.py scene_share VIEW.png PICTURE.png [--least 0.8]
  the share of pixels that show the scene (not PICTURE's background) in both: the view's must be
  at least --least of the picture's (an empty view has none).
    pvpython gui_screen.py changed A.png B.png [--least 0.002]
  the share of pixels that differ visibly (by more than 40 of 255) between two views of one size
  must be at least --least (a live view that stopped updating has none).
    pvpython gui_screen.py colour WINDOW.png R,G,B [--least 1000]
  at least --least pixels of that colour (ParaView's help draws a proxy's property table with a
  yellow-green header, 154,205,50; its generic page has none).
    pvpython gui_screen.py for_docs WINDOW.png OUT.png
  the window as a smaller PNG, for the docs.
"""
import argparse
import os
import struct
import sys
import time

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "images"))
import compare_png  # noqa: E402 (tests/images: its PNG reading)

VISIBLE = 40  # of 255: a channel differing by more than this is a visible difference


def read_xwd(path):
    """The screen as rows of RGB, top row first (Xvfb's 24-bit XWD: 32-bit pixels, R in bits 16-23)."""
    with open(path, "rb") as f:
        raw = f.read()
    fields = struct.unpack(">25I", raw[:100])
    header, width, height, bits, per_line, byte_order, colours = (fields[0], fields[4], fields[5], fields[11],
                                                                  fields[12], fields[7], fields[19])
    if bits != 32:
        sys.exit("gui_screen.py: error: %s: %d bits per pixel, not 32" % (path, bits))
    words = numpy.frombuffer(raw, ">u4" if byte_order else "<u4", count=per_line // 4 * height,
                             offset=header + 12 * colours).reshape(height, per_line // 4)[:, :width]
    return numpy.stack([(words >> 16) & 255, (words >> 8) & 255, words & 255], axis=2).astype(numpy.int16)


def read_png(path):
    return compare_png.pixels(path)[::-1]  # top row first, as on the screen


def write_png(path, rgb, compression=5):
    image = vtkImageData()
    image.SetDimensions(rgb.shape[1], rgb.shape[0], 1)
    image.GetPointData().SetScalars(numpy_to_vtk(numpy.ascontiguousarray(rgb[::-1].reshape(-1, 3).astype(numpy.uint8))))
    writer = vtkPNGWriter()
    writer.SetCompressionLevel(compression)
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def background_of(picture):
    colours, counts = numpy.unique(picture.reshape(-1, 3), axis=0, return_counts=True)
    return colours[counts.argmax()]


def is_background(rgb, background):
    return (numpy.abs(rgb - background) <= 2).all(axis=2)


def box_of(mask):
    """(top, bottom, left, right) of the True pixels, or None when there are too few for a view."""
    if mask.sum() < 200 * 150:
        return None
    rows, columns = numpy.flatnonzero(mask.any(axis=1)), numpy.flatnonzero(mask.any(axis=0))
    return rows[0], rows[-1] + 1, columns[0], columns[-1] + 1


def view_box(screen, background):
    """Where the view is; with no background to look for, the whole screen once a window covers most of it."""
    if background is not None:
        return box_of(is_background(screen, background))
    return (0, screen.shape[0], 0, screen.shape[1]) if (screen > 0).any(axis=2).mean() > 0.5 else None


def screen_when_shown(path, background, args):
    """The screen once it shows the view (and has stayed still), with the view's box (the whole
    screen without a background to look for); box None: never shown."""
    deadline = time.time() + args.seconds
    screen = read_xwd(path)
    while view_box(screen, background) is None and time.time() < deadline:
        time.sleep(0.25)
        screen = read_xwd(path)
    if view_box(screen, background) is None:
        return screen, None
    time.sleep(args.then)
    screen, still_since = read_xwd(path), time.time()
    while args.still > 0 and time.time() - still_since < args.still and time.time() < deadline:
        time.sleep(0.25)
        now = read_xwd(path)
        if not numpy.array_equal(now, screen):
            screen, still_since = now, time.time()
    return screen, view_box(screen, background)


def grab(args):
    screen, box = screen_when_shown(args.screen, background_of(read_png(args.like)) if args.like else None, args)
    lit = (screen > 0).any(axis=2)
    window = screen[:lit.any(axis=1).nonzero()[0][-1] + 1, :lit.any(axis=0).nonzero()[0][-1] + 1] if lit.any() else screen
    write_png(args.window, window)
    if box is None:
        print("no render view on the screen within %g s (the window is in %s)" % (args.seconds, args.window))
        return 1
    if not args.like:
        return 0
    top, bottom, left, right = box
    bottom, right = bottom - (bottom - top) % 2, right - (right - left) % 2  # pvpython renders even sizes only
    write_png(args.view, screen[top:bottom, left:right])
    print("view %dx%d at %d,%d" % (right - left, bottom - top, left, top))
    return 0


def scene_share(args):
    view, picture = read_png(args.view), read_png(args.picture)
    background = background_of(picture)
    ours, theirs = 1 - is_background(view, background).mean(), 1 - is_background(picture, background).mean()
    print("the scene covers %.4f of the GUI's view, %.4f of the picture (at least %.2f of it wanted)"
          % (ours, theirs, args.least))
    return 0 if theirs > 0 and ours >= args.least * theirs else 1


def changed(args):
    a, b = read_png(args.a), read_png(args.b)
    if a.shape != b.shape:
        print("the views differ in size: %dx%d and %dx%d" % (a.shape[1], a.shape[0], b.shape[1], b.shape[0]))
        return 1
    share = float((numpy.abs(a - b).max(axis=2) > VISIBLE).mean())
    print("%.4f of the view's pixels changed visibly (at least %.4f wanted)" % (share, args.least))
    return 0 if share >= args.least else 1


def colour(args):
    wanted = numpy.array([int(c) for c in args.rgb.split(",")])
    count = int((numpy.abs(read_png(args.window) - wanted).max(axis=2) <= 2).sum())
    print("%d pixels of %s (at least %d wanted)" % (count, args.rgb, args.least))
    return 0 if count >= args.least else 1


def for_docs(args):
    """Five bits a channel: the picture stays as it looks and its PNG shrinks to about half."""
    write_png(args.out, read_png(args.window) & 0xF8, compression=9)
    return 0


def main(argv):
    parser = argparse.ArgumentParser(description="what the ParaView GUI shows, from Xvfb's screen file")
    modes = parser.add_subparsers(dest="mode", required=True)
    g = modes.add_parser("grab")
    g.add_argument("screen")
    g.add_argument("window")
    g.add_argument("view", nargs="?", default="")
    g.add_argument("--like", default="", help="a picture of the scene: its background is the view's")
    g.add_argument("--seconds", type=float, default=60.0)
    g.add_argument("--still", type=float, default=1.0)
    g.add_argument("--then", type=float, default=0.0)
    # The comparing modes: two files and a least figure each.
    for mode, first, second, least in (("scene_share", "view", "picture", 0.8), ("changed", "a", "b", 0.002),
                                       ("colour", "window", "rgb", 1000), ("for_docs", "window", "out", None)):
        m = modes.add_parser(mode)
        m.add_argument(first)
        m.add_argument(second)
        if least is not None:
            m.add_argument("--least", type=type(least), default=least)
    args = parser.parse_args(argv)
    if args.mode == "grab" and bool(args.view) != bool(args.like):
        parser.error("grab: VIEW.png and --like go together")
    return {"grab": grab, "scene_share": scene_share, "changed": changed, "colour": colour,
            "for_docs": for_docs}[args.mode](args)


if __name__ == "__main__":
    code = main(sys.argv[1:])
    sys.stdout.flush()
    sys.exit(code)
