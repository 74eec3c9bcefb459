#!/usr/bin/env python3
"""Writes mouse_navigation.json next to this file: a desk session with a mouse and no touch
(trace format version 2, which stores the buttons and modifiers). An L-shaped plate is
painted with the brush holding the left button; then, with the ink tool selected, a right
drag orbits the camera and a middle drag pans it, the wheel zooms in (camera.zoom, as the
SDL backend turns notches into actions), the navigate tool pans with a Shift+left drag,
and back on the ink tool a left drag draws one ink line. The picture shows the plate from
the navigated view and that one line: none of the navigation drags leaves ink.

tests/edit/trace_navigation_test.cpp replays it and checks the camera against the same
steps applied directly: keep NAVIGATION below and kNavigation there the same. The drags'
positions are dyadic fractions, exact in the file and in float, so the camera can be
compared bit for bit (the other strokes are rounded to 5 decimals)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "content", "traces"))
from trace_script import MIDDLE, PRIMARY, SECONDARY, SHIFT, TraceScript  # noqa: E402

script = TraceScript()
act = script.act


def line(a, b, n, digits=None):
    """n + 1 points from a to b (n moves after the press), rounded to `digits` decimals."""
    pts = [(a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n) for i in range(n + 1)]
    return pts if digits is None else [(round(x, digits), round(y, digits)) for x, y in pts]


# (tool, buttons, modifiers, start, end) of each navigation drag, 16 moves each, or
# ("zoom", factor) for a wheel event.
NAVIGATION = [
    ("ink", SECONDARY, 0, (0.4375, 0.5), (0.5625, 0.4375)),  # orbit
    ("ink", MIDDLE, 0, (0.5, 0.5), (0.46875, 0.53125)),  # pan
    ("zoom", 1.1),  # one notch
    ("zoom", 1.21),  # two notches in one event
    ("navigate", PRIMARY, SHIFT, (0.625, 0.625), (0.5859375, 0.6015625)),  # pan
]

act("tool.brush")
act("shape.category", "generic")
# The L: a bar in rows of left-button strokes, and an upright at its left end.
for row in range(5):
    y = 0.42 + 0.03 * row
    script.mouse(line((0.33, y), (0.64, y + 0.02), 40, 5), PRIMARY, after=0.05)
for x in (0.34, 0.37):
    script.mouse(line((x, 0.42), (x + 0.01, 0.24), 30, 5), PRIMARY, after=0.05)
script.pause(0.8)  # the brush commits the plate (0.6 s after the last stroke)

tool = None
for step in NAVIGATION:
    if step[0] == "zoom":
        act("camera.zoom", step[1], pause=0.2)
        continue
    name, buttons, modifiers, a, b = step
    if name != tool:
        act("tool." + name)
        tool = name
    script.mouse(line(a, b, 16), buttons, modifiers, after=0.2)

act("tool.ink")
script.mouse(line((0.25, 0.8), (0.7, 0.76), 40, 5), PRIMARY)

script.write(os.path.join(HERE, "mouse_navigation.json"))
