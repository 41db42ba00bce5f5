#!/usr/bin/env python3
"""An independent reading of the QGroundControl plans Seeker exports (issue 29's proof).

Written from QGC's plan format (fileType "Plan", version 1; mission items with params[4:6] =
latitude, longitude; geoFence polygons and circles with "inclusion"), not from Seeker's code:
for several seeds of geo-tempelhof, the planned home and every waypoint lie inside an inclusion
polygon and outside every exclusion polygon and circle. A plan that the pre-flight checks refuse
is not written (exit 1), and that is fine; at least three seeds must give plans. The reader
itself is checked on two plans made wrong on purpose.

Usage: test_qgc_reading.py SEEKER_CLI SOURCE_DIR
"""
import json
import math
import os
import subprocess
import sys
import tempfile


def inside(poly, lat, lon):
    c = False
    for k in range(len(poly)):
        (y1, x1), (y2, x2) = poly[k], poly[(k + 1) % len(poly)]
        if (y1 > lat) != (y2 > lat) and lon < (x2 - x1) * (lat - y1) / (y2 - y1) + x1:
            c = not c
    return c


def metres(a, b):
    la1, lo1, la2, lo2 = map(math.radians, (a[0], a[1], b[0], b[1]))
    h = math.sin((la2 - la1) / 2) ** 2 + math.cos(la1) * math.cos(la2) * math.sin((lo2 - lo1) / 2) ** 2
    return 2 * 6371008.8 * math.asin(math.sqrt(h))


def violations(plan):
    assert plan["fileType"] == "Plan" and plan["version"] == 1
    pts = [("home", *plan["mission"]["plannedHomePosition"][:2])]
    for i, it in enumerate(plan["mission"]["items"]):
        if it["type"] == "SimpleItem" and it["command"] == 16:
            pts.append((f"item {i}", it["params"][4], it["params"][5]))
    fence = plan["geoFence"]
    inc = [f["polygon"] for f in fence["polygons"] if f["inclusion"]]
    exc = [f["polygon"] for f in fence["polygons"] if not f["inclusion"]]
    circles = [f["circle"] for f in fence.get("circles", []) if not f["inclusion"]]
    out = []
    for name, lat, lon in pts:
        if not any(inside(p, lat, lon) for p in inc):
            out.append(f"{name} outside the inclusion fence")
        out += [f"{name} inside an exclusion polygon" for p in exc if inside(p, lat, lon)]
        out += [f"{name} inside an exclusion circle" for c in circles if metres((lat, lon), c["center"]) <= c["radius"]]
    return out, len(pts)


def main(cli, src):
    scenario = os.path.join(src, "scenarios", "geo-tempelhof.json")
    written = 0
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(1, 7):
            path = os.path.join(tmp, f"s{seed}.plan")
            r = subprocess.run([cli, "export", scenario, "--seed", str(seed), "--format", "plan", "-o", path], capture_output=True, text=True)
            if r.returncode != 0:
                assert "pre-flight check" in r.stderr and not os.path.exists(path), r.stderr
                continue
            plan = json.load(open(path))
            bad, n = violations(plan)
            assert not bad, f"seed {seed}: {bad}"
            assert n > 10, f"seed {seed}: only {n} points"
            written += 1
            last = plan
        assert written >= 3, f"only {written} of 6 seeds gave a plan"
        # The reader catches what it should: a waypoint in the exclusion circle, one off the map.
        wp = [i for i in last["mission"]["items"] if i["type"] == "SimpleItem" and i["command"] == 16]
        circle = [f["circle"] for f in last["geoFence"]["circles"] if not f["inclusion"]][0]
        wp[2]["params"][4], wp[2]["params"][5] = circle["center"]
        wp[3]["params"][4] += 1.0
        bad, _ = violations(last)
        assert any("exclusion circle" in b for b in bad) and any("inclusion" in b for b in bad), bad
    print(f"{written} of 6 plans read: every waypoint and the home inside the inclusion fence, outside every exclusion")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
