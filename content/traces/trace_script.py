"""Shared by the scripts that write traces (content/traces/make_*.py, and the test traces
under tests/replay/traces): events on a clock - UI actions, pen strokes sampled at a rate,
pauses - and the trace file. The traces are data; the scripts are how they were made."""
import json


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

    def pause(self, seconds):
        self.t += seconds

    def write(self, path):
        with open(path, "w") as f:
            json.dump({"version": 1, "view": [1280, 800], "events": self.events}, f, separators=(",", ":"))
            f.write("\n")
        print(f"{len(self.events)} events, {self.t:.1f} s")


def path(f, n):
    """n samples of f over [0, 1]."""
    return [f(i / (n - 1)) for i in range(n)]
