"""Writes the InstrumentToModel a registration would give an instrument entering along a plan:
its base at the plan's first point, its axis (x) along the plan's first 10 points, z as near up as
that allows.   python3 entry_transform.py PLAN.json OUT.json"""
import json
import math
import sys


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


p = json.load(open(sys.argv[1]))["points"]
x = unit([p[10][i] - p[0][i] for i in range(3)])
y = unit([-x[1], x[0], 0.0])  # up x along
z = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
matrix = [[x[i], y[i], z[i], p[0][i]] for i in range(3)] + [[0, 0, 0, 1]]
json.dump({"name": "InstrumentToModel", "matrix": matrix}, open(sys.argv[2], "w"))
