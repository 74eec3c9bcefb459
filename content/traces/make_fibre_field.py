#!/usr/bin/env python3
"""Writes fibre_field.json next to this file: the fibre-field demo (a golden image and the
"fibre field frame" bench step). Two families of fibres (collagen and elastin) are
sketched in the texture tool's frame, grown with texture.synthesize, and the camera flies
into the field (pinch zooms past the nearest distance), so the golden shows the layers in
depth, their fading and the wrap. Run: python3 content/traces/make_fibre_field.py"""
import math
import os

from trace_script import TraceScript

script = TraceScript()
act = script.act


def stroke(points, pressure=0.6):
    script.stroke(points, pressure, after=0.1)


act("tool.texture")
act("texture.color", "collagen")
for i in range(6):
    y0 = 0.3 + 0.075 * i
    stroke([(0.36 + 0.27 * s, y0 + 0.04 * s + 0.01 * math.sin(8 * s + i)) for s in (k / 19 for k in range(20))])
act("texture.color", "elastin")
for i in range(3):
    x0 = 0.41 + 0.07 * i
    stroke([(x0 + 0.03 * s, 0.27 + 0.44 * s) for s in (k / 17 for k in range(18))], pressure=0.4)
act("texture.synthesize", pause=1.5)
for _ in range(6):
    act("camera.zoom", 2.5, pause=0.1)
act("tool.ink")

script.write(os.path.join(os.path.dirname(os.path.abspath(__file__)), "fibre_field.json"))
