#!/usr/bin/env python3
"""Writes fill.json next to this file: a golden-image trace of a filled container. A
Y-shaped vessel is painted with the brush, four red cells and one white cell in its trunk,
the fill tool picks the vessel and fill.run fills every branch with clones; the camera then
orbits a little so the clones' depths show."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "content", "traces"))
from trace_script import TraceScript  # noqa: E402

script = TraceScript()
act = script.act


def stroke(points, pressure=0.9):
    script.stroke(points, pressure, after=0.1)


def line(a, b, n=50):
    return [(a[0] + (b[0] - a[0]) * i / (n - 1), a[1] + (b[1] - a[1]) * i / (n - 1)) for i in range(n)]


act("tool.brush")
act("shape.category", "vessel")
fork = (0.45, 0.5)
for tip in ((0.1, 0.5), (0.85, 0.2), (0.85, 0.8)):
    for off in (-0.03, 0.0, 0.03):
        stroke(line((fork[0], fork[1] + off), (tip[0], tip[1] + off)))
script.pause(0.8)
act("shape.category", "red_cell")
for x, dy in ((0.17, -0.02), (0.24, 0.02), (0.31, -0.015), (0.38, 0.02)):
    stroke([(x, 0.5 + dy), (x + 0.004, 0.5 + dy)], pressure=0.45)
    script.pause(0.8)
act("shape.category", "white_cell")
stroke([(0.28, 0.5), (0.283, 0.5)], pressure=0.55)
script.pause(0.8)
act("tool.fill")
stroke([(0.2, 0.46), (0.2, 0.46)], pressure=0.6)
act("fill.run", pause=0.3)
act("tool.ink")
act("camera.orbit", "0.08 0.05", pause=0.3)

script.write(os.path.join(HERE, "fill.json"))
