#!/usr/bin/env python3
"""Writes content/traces/demo.json: the bundled demo trace that `deploy/run.sh` replays
headless and the benchmarks use. It is an ink sketch of a vessel with a branch, cells
inside it and collagen fibres around it, drawn with a pen at a person's pace (about 120
samples a second, pressure rising and falling along each stroke).

The trace is data; this script is how it was made, kept so the next change can be made
the same way. Run: python3 content/traces/make_demo.py"""
import json
import math
import random

rng = random.Random(20261213)
events = []
t = 0.3
pid = 0


def stroke(points, speed=0.9, pmax=0.8):
    """Pen down at points[0], moves through the rest at `speed` view units per second."""
    global t, pid
    n = len(points)
    for i, (x, y) in enumerate(points):
        if i:
            px, py = points[i - 1]
            t += max(1 / 120, math.hypot(x - px, y - py) / speed)
        u = i / max(1, n - 1)
        p = pmax * (0.35 + 0.65 * math.sin(math.pi * min(1.0, 0.15 + 0.85 * u)))
        phase = "down" if i == 0 else "up" if i == n - 1 else "move"
        events.append({"t": round(t, 4), "type": "pen", "phase": phase,
                       "x": round(min(max(x, 0), 1), 5), "y": round(min(max(y, 0), 1), 5),
                       "p": round(p, 4), "id": pid})
    pid += 1
    t += 0.25 + rng.random() * 0.2


def curve(f, a, b, n):
    return [f(a + (b - a) * i / (n - 1)) for i in range(n)]


events.append({"t": 0.1, "type": "action", "name": "tool.ink"})
# Vessel walls, a gentle S across the canvas, and a branch leaving the upper wall.
wall = lambda off: (lambda s: (s, 0.52 + 0.06 * math.sin(5.0 * s) + off))
stroke(curve(wall(-0.07), 0.12, 0.92, 90))
stroke(curve(wall(0.07), 0.12, 0.92, 90))
upper = lambda x: 0.52 + 0.06 * math.sin(5.0 * x) - 0.07
stroke(curve(lambda s: (0.50 + 0.28 * s, upper(0.50) - 0.33 * s * (1.15 - 0.3 * s)), 0.0, 1.0, 50))
stroke(curve(lambda s: (0.64 + 0.24 * s, upper(0.64) - 0.28 * s * (1.15 - 0.3 * s)), 0.0, 1.0, 50))
# Cells in the vessel: small loops.
for cx in (0.2, 0.33, 0.47, 0.7, 0.84):
    cy = 0.52 + 0.06 * math.sin(5.0 * cx) + rng.uniform(-0.02, 0.02)
    r = rng.uniform(0.018, 0.026)
    stroke(curve(lambda a: (cx + r * math.cos(a) * 0.625, cy + r * math.sin(a)), 0, 2 * math.pi * 1.05, 28),
           speed=0.5, pmax=0.6)
# Collagen fibres below, roughly aligned.
for k in range(7):
    x0, y0 = 0.15 + 0.1 * k + rng.uniform(-0.02, 0.02), 0.78 + rng.uniform(-0.04, 0.04)
    ang = 0.35 + rng.uniform(-0.12, 0.12)
    L = rng.uniform(0.12, 0.2)
    stroke(curve(lambda s: (x0 + L * s * math.cos(ang), y0 - L * s * math.sin(ang) + 0.01 * math.sin(9 * s)),
                 0, 1, 24), speed=1.2, pmax=0.5)
# A mistake, undone and redone, so the replay exercises the edit actions.
stroke(curve(lambda s: (0.3 + 0.2 * s, 0.2 + 0.02 * s), 0, 1, 16))
events.append({"t": round(t, 4), "type": "action", "name": "edit.undo"})
t += 0.4
events.append({"t": round(t, 4), "type": "action", "name": "edit.redo"})
t += 0.3
events.append({"t": round(t, 4), "type": "action", "name": "edit.undo"})

with open(__file__.replace("make_demo.py", "demo.json"), "w") as f:
    json.dump({"version": 1, "view": [1280, 800], "events": events}, f, separators=(",", ":"))
    f.write("\n")
print(f"{len(events)} events, {t:.1f} s")
