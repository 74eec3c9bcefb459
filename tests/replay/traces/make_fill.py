#!/usr/bin/env python3
"""Writes fill.json next to this file: a golden-image trace of a filled container. A
Y-shaped vessel is painted with the brush, four red cells and one white cell in its trunk,
the fill tool picks the vessel and fill.run fills every branch with clones; the camera then
orbits a little so the clones' depths show."""
import json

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


def stroke(points, pressure=0.9, rate=120):
    global t, pid
    for i, (x, y) in enumerate(points):
        phase = "down" if i == 0 else "up" if i == len(points) - 1 else "move"
        events.append({"t": round(t, 4), "type": "pen", "phase": phase, "x": round(x, 5), "y": round(y, 5),
                       "p": pressure, "id": pid})
        t += 1 / rate
    pid += 1
    t += 0.1


def line(a, b, n=50):
    return [(a[0] + (b[0] - a[0]) * i / (n - 1), a[1] + (b[1] - a[1]) * i / (n - 1)) for i in range(n)]


act("tool.brush")
act("shape.category", "vessel")
fork = (0.45, 0.5)
for tip in ((0.1, 0.5), (0.85, 0.2), (0.85, 0.8)):
    for off in (-0.03, 0.0, 0.03):
        stroke(line((fork[0], fork[1] + off), (tip[0], tip[1] + off)))
t += 0.8
act("shape.category", "red_cell")
for x, dy in ((0.17, -0.02), (0.24, 0.02), (0.31, -0.015), (0.38, 0.02)):
    stroke([(x, 0.5 + dy), (x + 0.004, 0.5 + dy)], pressure=0.45)
    t += 0.8
act("shape.category", "white_cell")
stroke([(0.28, 0.5), (0.283, 0.5)], pressure=0.55)
t += 0.8
act("tool.fill")
stroke([(0.2, 0.46), (0.2, 0.46)], pressure=0.6)
act("fill.run", pause=0.3)
act("tool.ink")
act("camera.orbit", "0.08 0.05", pause=0.3)

with open(__file__.replace("make_fill.py", "fill.json"), "w") as f:
    json.dump({"version": 1, "view": [1280, 800], "events": events}, f, separators=(",", ":"))
    f.write("\n")
print(f"{len(events)} events, {t:.1f} s")
