#!/usr/bin/env python3
"""Writes fibre_field.json next to this file: the fibre-field demo (a golden image and the
"fibre field frame" bench step). Two
families of fibres (collagen and elastin) are sketched in the texture tool's frame, grown
with texture.synthesize, and the camera flies into the field (pinch zooms past the nearest
distance), so the golden shows the layers in depth, their fading and the wrap."""
import json
import math

events = []
t = 0.2
pid = 0


def act(name, value=None, pause=0.15):
    global t
    e = {"t": round(t, 4), "type": "action", "name": name}
    if value is not None:
        e["value"] = value
    events.append(e)
    t += pause


def stroke(points, pressure=0.6, rate=120):
    global t, pid
    for i, (x, y) in enumerate(points):
        phase = "down" if i == 0 else "up" if i == len(points) - 1 else "move"
        events.append({"t": round(t, 4), "type": "pen", "phase": phase, "x": round(x, 5), "y": round(y, 5),
                       "p": pressure, "id": pid})
        t += 1 / rate
    pid += 1
    t += 0.1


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

with open(__file__.replace("make_fibre_field.py", "fibre_field.json"), "w") as f:
    json.dump({"version": 1, "view": [1280, 800], "events": events}, f, separators=(",", ":"))
    f.write("\n")
print(f"{len(events)} events, {t:.1f} s")
