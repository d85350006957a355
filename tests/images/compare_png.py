"""Compares two pictures as a person would: the share of pixels that differ visibly (any channel by
more than --tolerance of 255) must not exceed --max-share. Prints both figures. Runs in pvpython
(VTK's PNG reader, numpy).

    pvpython tests/images/compare_png.py BASELINE.png PICTURE.png [--tolerance 40] [--max-share 0.02]
"""
import argparse
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def pixels(path):
    reader = vtkPNGReader()
    if not reader.CanReadFile(path):
        sys.exit("compare_png.py: error: %s: not a PNG picture" % path)
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(numpy.int16)
    return values[:, :3].reshape(height, width, 3)


def main(argv):
    parser = argparse.ArgumentParser(description="share of visibly different pixels between two PNGs")
    parser.add_argument("baseline")
    parser.add_argument("picture")
    parser.add_argument("--tolerance", type=int, default=40, help="a channel differing by more than this is visible")
    parser.add_argument("--max-share", type=float, default=0.02, help="largest share of visibly different pixels")
    args = parser.parse_args(argv)
    a, b = pixels(args.baseline), pixels(args.picture)
    if a.shape != b.shape:
        print("%s is %dx%d, %s is %dx%d" % (args.baseline, a.shape[1], a.shape[0], args.picture, b.shape[1], b.shape[0]))
        return 1
    difference = numpy.abs(a - b).max(axis=2)
    share = float((difference > args.tolerance).mean())
    print("%.4f of the pixels differ visibly (limit %.4f), mean difference %.2f of 255"
          % (share, args.max_share, float(difference.mean())))
    return 0 if share <= args.max_share else 1


if __name__ == "__main__":
    code = main(sys.argv[1:])
    sys.stdout.flush()
    sys.exit(code)
