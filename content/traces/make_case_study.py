#!/usr/bin/env python3
"""Writes content/traces/case_study.json: the bundled case study (paper Section 3.4 and
Figure 5), as far as the landed capabilities go. With the brush, a person paints a
branching vessel in three overlapping passes, orbits the view an eighth of a turn and
paints a side branch that blends into it, comes back to the front and paints red and
white blood cells inside the vessel, each committed by lifting the pen for a moment. Then
the vessel is filled with clones of those cells (the fill tool), and collagen and elastin
fibres are sketched in the texture tool's frame and grown into the endless field around
the vessel. The story starts (paper 5): bacteria painted in the tissue below the vessel
wander (random motion is theirs by default), an arrow drawn from a white blood cell - fast
out of the vessel, slowly toward the bacteria - is its trajectory, and the story plays
while the fibres are sketched.

Later capabilities extend this script (flow, the cut, the story) rather than starting
another. Run: python3 content/traces/make_case_study.py"""
import math
import os

from trace_script import TraceScript, path

script = TraceScript()
act, stroke = script.act, script.stroke


def commit_pause():
    script.pause(0.8)  # longer than the brush's commit delay: the region becomes a shape


def vessel_axis(s):
    return 0.14 + 0.74 * s, 0.56 + 0.05 * math.sin(4.0 * s)


act("tool.brush")
act("shape.category", "vessel")
# The main vessel: three overlapping passes along a gentle S make a band ~0.17 view high.
for off in (-0.045, 0.0, 0.045):
    stroke(path(lambda s: (vessel_axis(s)[0], vessel_axis(s)[1] + off), 70))
# A branch leaving the vessel up and to the right (the Y of the paper's Figure 5).
for off in (-0.025, 0.02):
    stroke(path(lambda s: (0.5 + 0.28 * s + off, 0.52 - 0.36 * s), 45), pressure=0.75)
commit_pause()

# An eighth of a turn around the vessel; a side branch painted from there, starting over
# the vessel, blends into it and leaves it toward the viewer of the first view.
act("camera.orbit", "0.25 0", pause=0.3)
for off in (-0.012, 0.012):
    stroke(path(lambda s: (0.46 + off + 0.02 * s, 0.58 + 0.26 * s), 36), pressure=0.75)
commit_pause()
act("camera.reset", pause=0.3)

# Blood cells inside the vessel: small round dabs, each its own shape.
act("shape.category", "red_cell")
for cx in (0.22, 0.36, 0.62, 0.78):
    cy = vessel_axis((cx - 0.14) / 0.74)[1]
    stroke(path(lambda s: (cx + 0.012 * math.cos(7 * s) / 1.6, cy + 0.012 * math.sin(7 * s)), 16), pressure=0.55)
    commit_pause()
act("shape.category", "white_cell")
for cx in (0.29, 0.7):
    cy = vessel_axis((cx - 0.14) / 0.74)[1] + 0.02
    stroke(path(lambda s: (cx + 0.015 * math.cos(7 * s) / 1.6, cy + 0.015 * math.sin(7 * s)), 16), pressure=0.7)
    commit_pause()

# The cell distribution (paper 4.2, Figure 5): the vessel is chosen as the container with
# the fill tool, and the six cells painted inside it are the exemplar it is filled from.
act("tool.fill")
vx, vy = vessel_axis(0.45)
stroke([(0.14 + 0.74 * 0.45, vy), (0.14 + 0.74 * 0.45, vy)], pressure=0.6)
act("fill.run", pause=0.4)

# The story (paper 5). Bacteria in the tissue below the vessel: short dabs, each a shape
# of its own that wanders once the story plays.
act("tool.brush")
act("shape.category", "bacterium")
for bx, by in ((0.56, 0.80), (0.66, 0.85), (0.75, 0.79)):
    stroke(path(lambda s: (bx + 0.03 * s, by + 0.008 * s), 10), pressure=0.45)
    commit_pause()
# The arrow (paper 5.1, Figure 6): from the white cell at x = 0.29, drawn fast down out of
# the vessel, then slowly toward the bacteria. It is sampled by drawing time: the cell
# moves about three times faster along the first part than along the second.
act("tool.arrow")
wx = 0.29
wy = vessel_axis((wx - 0.14) / 0.74)[1] + 0.02
fast = path(lambda s: (wx + 0.04 * s, wy + 0.16 * s), 12)
slow = path(lambda s: (wx + 0.04 + 0.22 * s, wy + 0.16 + 0.05 * s), 48)
stroke(fast + slow[1:], pressure=0.6, rate=60)
act("timeline.play", pause=0.2)

# The collagen fibres around the vessel (paper 4.1): a small exemplar sketched in the
# texture tool's frame (centred, half the view high: x in [0.344, 0.656], y in [0.25, 0.75]),
# two families of wavy fibres, grown into an endless 3D field with a dolly zoom.
act("tool.texture")
act("texture.color", "collagen")
for i in range(7):
    y0 = 0.30 + 0.065 * i
    stroke(path(lambda s: (0.36 + 0.27 * s, y0 + 0.05 * s + 0.008 * math.sin(9 * s + i)), 24),
           pressure=0.5 + 0.05 * (i % 3))
act("texture.color", "elastin")
for i in range(3):
    x0 = 0.40 + 0.08 * i
    stroke(path(lambda s: (x0 + 0.04 * s, 0.28 + 0.42 * s + 0.0 * s), 22), pressure=0.4)
act("texture.synthesize", pause=1.6)  # the dolly zoom takes 1.2 s
act("tool.ink")

script.write(os.path.join(os.path.dirname(os.path.abspath(__file__)), "case_study.json"))
