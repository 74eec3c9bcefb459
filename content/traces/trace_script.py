"""Shared by the scripts that write traces (content/traces/make_*.py, and the test traces
under tests/replay/traces): events on a clock - UI actions, pen strokes and mouse drags
sampled at a rate, pauses - and the trace file (docs/trace-format.md, version 2). The
traces are data; the scripts are how they were made."""
import json

# PointerEvent bits (src/input/pointer_event.hpp), as trace version 2 stores them.
PRIMARY, SECONDARY, MIDDLE = 1, 2, 4
SHIFT, CTRL, ALT = 1, 2, 4
MOUSE_ID = 0  # the SDL backend's id for the mouse


class TraceScript:
    def __init__(self, t=0.2):
        self.events = []
        self.t = t
        self.pid = 0

    def act(self, name, value=None, pause=0.15):
        e = {"t": round(self.t, 4), "type": "action", "name": name}
        if value is not None:
            e["value"] = value
        self.events.append(e)
        self.t += pause

    def stroke(self, points, pressure=0.9, rate=120, after=0.12):
        """One pen contact through `points` at `rate` samples per second."""
        for i, (x, y) in enumerate(points):
            phase = "down" if i == 0 else "up" if i == len(points) - 1 else "move"
            self.events.append({"t": round(self.t, 4), "type": "pen", "phase": phase, "x": round(x, 5),
                                "y": round(y, 5), "p": pressure, "id": self.pid})
            self.t += 1 / rate
        self.pid += 1
        self.t += after

    def mouse(self, points, buttons=PRIMARY, modifiers=0, rate=120, after=0.12):
        """One mouse contact through `points` holding `buttons` with `modifiers`, as the
        app records one: the pointer hovers to the first point (nothing pressed), then
        the press, the moves and the release, which carries the buttons just released.
        Positions are written as given (json writes the shortest exact spelling), so
        round them where exact values do not matter."""
        x0, y0 = points[0]
        self.events.append(self._mouse_event("hover", x0, y0, 0, modifiers))
        self.t += 1 / rate
        for i, (x, y) in enumerate(points):
            phase = "down" if i == 0 else "up" if i == len(points) - 1 else "move"
            self.events.append(self._mouse_event(phase, x, y, buttons, modifiers))
            self.t += 1 / rate
        self.t += after

    def _mouse_event(self, phase, x, y, buttons, modifiers):
        e = {"t": round(self.t, 4), "type": "mouse", "phase": phase, "x": x, "y": y}
        # As the app's writer does: buttons only where they differ from the phase's
        # implied ones (none while hovering, the primary otherwise), modifiers when held.
        if buttons != (0 if phase == "hover" else PRIMARY):
            e["buttons"] = buttons
        if modifiers:
            e["modifiers"] = modifiers
        return e

    def pause(self, seconds):
        self.t += seconds

    def write(self, path):
        with open(path, "w") as f:
            json.dump({"version": 2, "view": [1280, 800], "events": self.events}, f, separators=(",", ":"))
            f.write("\n")
        print(f"{len(self.events)} events, {self.t:.1f} s")


def path(f, n):
    """n samples of f over [0, 1]."""
    return [f(i / (n - 1)) for i in range(n)]
