#!/usr/bin/env python3
"""Writes big_plate.json next to this file: a golden-image trace of a broad shape. A plate
is painted over half the view in rows of brush strokes (a generic, opaque shape, so its
shading and outline show plainly) and a skin layer across the bottom of the view; the
picture is taken from the view they were painted in, where their outlines must follow
the exact surface without flat facets or dark slivers of outline along them."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "content", "traces"))
from trace_script import TraceScript  # noqa: E402

script = TraceScript()
act = script.act


def line(a, b, n=60):
    return [(a[0] + (b[0] - a[0]) * i / (n - 1), a[1] + (b[1] - a[1]) * i / (n - 1)) for i in range(n)]


act("tool.brush")
act("shape.category", "generic")
y = 0.22
while y <= 0.62:
    script.stroke(line((0.3, y), (0.72, y + 0.04)), after=0.05)
    y += 0.03
script.pause(0.8)
act("shape.category", "skin")
for y in (0.8, 0.83, 0.86):
    script.stroke(line((0.05, y), (0.95, y - 0.02)), after=0.05)
script.pause(0.8)
act("tool.ink")

script.write(os.path.join(HERE, "big_plate.json"))
