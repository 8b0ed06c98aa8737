#!/usr/bin/env python3
"""Checks the replay's charts against the run directory they were drawn from.

usage: check_replay_charts.py AUTOTEST_RESULT.json RUN_DIR

The page's #autotest moves the slider to sampled frames and reports, for each,
the time it shows, where each chart drew its cursor, the values each chart
plots for every robot, the robots per mode and the hierarchy edges drawn on the
arena. Everything expected here is computed from trajectories.csv,
run_info.json and events.csv alone (not from the page's data): the time of the
frame, the cursor's column from the chart's time axis, alpha_A and the
hierarchy index as recorded, the distance to the nearest threat that has
appeared, the mode counts without lost robots, and who follows whom by the
agents' rule (a Follow robot follows the closest Escape robot within R_s, else
every indexed robot within R_s with the lowest index, when it is below its
own). Prints one FAIL line per mismatch and exits 1 if there is any.
"""
import csv
import json
import math
import sys
from collections import defaultdict

MODES = {"align": 0, "escape": 1, "follow": 2}
CHARTS = ["modes", "alpha", "distance", "hierarchy"]
ALPHA_TOL = 6e-4      # the page holds alpha_A in thousandths
DISTANCE_TOL = 3e-3   # positions in millimetres, threats too
TIME_TOL = 6e-4       # times in milliseconds
CURSOR_TOL_PX = 1.5   # the cursor is a 1.5 px line on a whole pixel column


def main():
    result = json.load(open(sys.argv[1], encoding="utf-8"))
    run_dir = sys.argv[2]
    info = json.load(open(f"{run_dir}/run_info.json", encoding="utf-8"))
    rows = defaultdict(dict)  # t -> id -> row
    with open(f"{run_dir}/trajectories.csv", newline="") as f:
        for r in csv.DictReader(f):
            rows[float(r["t"])][int(r["id"])] = r
    times = sorted(rows)
    lost_changes = []  # (t, id, lost)
    with open(f"{run_dir}/events.csv", newline="") as f:
        for e in csv.DictReader(f):
            if e["kind"] in ("agent_lost", "agent_rejoined"):
                lost_changes.append((float(e["t"]), int(e["robot_id"]), e["kind"] == "agent_lost"))
    threats = info["threats"]
    rs = info["sensing_range"]
    problems = []

    def fail(msg):
        problems.append(msg)
        print("FAIL:", msg)

    charts = result.get("charts", [])
    names = [c["name"] for c in charts]
    if names != CHARTS:
        fail(f"charts are {names}, expected {CHARTS}")
    for c in charts:
        if c["drawn"] <= 0 or c["ink"] <= 0:
            fail(f"chart {c['name']} not drawn (drawn {c['drawn']}, ink {c['ink']})")
    by_name = {c["name"]: c for c in charts}
    if "distance" in by_name and (by_name["distance"]["ref"] is None or
                                  abs(by_name["distance"]["ref"] - info["safe_distance"]) > 1e-3):
        fail(f"danger radius line at {by_name['distance']['ref']}, run_info.json says {info['safe_distance']}")

    samples = result.get("samples", [])
    if len(samples) < min(9, len(times)) or len(samples) < 2:
        fail(f"{len(samples)} samples, expected {min(9, len(times))}")
    stride = result.get("stride", 1)
    t_first, t_last = times[0], times[-1]

    def lost_at(t):
        lost = set()
        for when, rid, is_lost in lost_changes:
            if when <= t + 1e-9:
                (lost.add if is_lost else lost.discard)(rid)
        return lost

    def nearest_threat(x, y, t):
        ds = [math.hypot(x - th["x"], y - th["y"]) for th in threats if th["appear_at_s"] <= t + 1e-9]
        return min(ds) if ds else None

    # The page holds positions to 1 mm: a follower with a robot within that of R_s, or two
    # Escape robots within that of the same distance, may be decided either way there.
    AMBIGUOUS_M = 0.002

    def follow_edges(at, lost):
        """The edges by the agents' rule, and the followers whose edges the page may decide otherwise."""
        robots = {i: r for i, r in at.items() if i not in lost}
        edges, ambiguous = set(), set()
        for u, a in robots.items():
            if a["mode"] != "follow":
                continue
            own = int(a["hierarchy"])
            seen = []
            for v, b in robots.items():
                d = math.hypot(float(b["x"]) - float(a["x"]), float(b["y"]) - float(a["y"]))
                if v != u and abs(d - rs) < AMBIGUOUS_M:
                    ambiguous.add(u)
                if v != u and d <= rs:
                    seen.append((d, v, b))
            escapes = sorted((d, v) for d, v, b in seen if b["mode"] == "escape")
            if len(escapes) > 1 and escapes[1][0] - escapes[0][0] < AMBIGUOUS_M:
                ambiguous.add(u)
            if escapes:
                edges.add((u, escapes[0][1]))
                continue
            indexed = [(v, int(b["hierarchy"])) for d, v, b in seen if b["mode"] != "align" and int(b["hierarchy"]) >= 1]
            if not indexed:
                continue
            lowest = min(k for _, k in indexed)
            if own >= 1 and lowest >= own:
                continue
            edges.update((u, v) for v, k in indexed if k == lowest)
        return edges, ambiguous

    previous_cursor = None
    any_distance = any_edges = any_drawn_edges = False
    alphas = set()
    for s in samples:
        label = f"slider {s['slider']}"
        if s["frame"] != s["slider"]:
            fail(f"{label}: the replay shows frame {s['frame']}")
        idx = min(s["slider"] * stride, len(times) - 1)
        t = times[idx]
        if s["t"] is None or abs(s["t"] - t) > TIME_TOL:
            fail(f"{label}: the replay's time is {s['t']}, trajectories.csv has t = {t} at that frame")
        # the cursor of every chart at the frame's time on the chart's axis
        for c, px in zip(charts, s["cursor"]):
            want = c["left"] + (t - t_first) / (t_last - t_first) * c["width"] if t_last > t_first else c["left"]
            if px is None or abs(px - want) > CURSOR_TOL_PX:
                fail(f"{label}: cursor of chart {c['name']} at x = {px}, t = {t} s is at x = {want:.1f}")
        if previous_cursor is not None and s["cursor"][0] is not None and previous_cursor is not None \
                and s["cursor"][0] <= previous_cursor:
            fail(f"{label}: the cursor did not move right with the slider ({previous_cursor} -> {s['cursor'][0]})")
        previous_cursor = s["cursor"][0]
        # the plotted values
        at = rows[t]
        lost = lost_at(t)
        counts = [0, 0, 0]
        for rid, r in at.items():
            if rid not in lost:
                counts[MODES[r["mode"]]] += 1
        if s["counts"] != counts:
            fail(f"{label}: robots per mode plotted {s['counts']}, trajectories.csv gives {counts}")
        values = s["values"]
        if sorted(int(k) for k in values) != sorted(at):
            fail(f"{label}: robots {sorted(values)} plotted, trajectories.csv has {sorted(at)}")
        for rid, r in at.items():
            v = values.get(str(rid))
            if v is None:
                continue
            if v["mode"] != MODES[r["mode"]]:
                fail(f"{label}: robot {rid}: mode {v['mode']}, trajectories.csv {r['mode']}")
            alpha = float(r["alpha_A"])
            alphas.add(round(alpha, 3))
            if v["alpha"] is None or abs(v["alpha"] - alpha) > ALPHA_TOL:
                fail(f"{label}: robot {rid}: alpha_A plotted {v['alpha']}, trajectories.csv {alpha}")
            if v["hierarchy"] != int(r["hierarchy"]):
                fail(f"{label}: robot {rid}: hierarchy index plotted {v['hierarchy']}, trajectories.csv {r['hierarchy']}")
            d = nearest_threat(float(r["x"]), float(r["y"]), t)
            any_distance = any_distance or d is not None
            if (d is None) != (v["distance"] is None) or (d is not None and abs(v["distance"] - d) > DISTANCE_TOL):
                fail(f"{label}: robot {rid}: distance to the nearest threat plotted {v['distance']}, computed {d}")
        want_edges, ambiguous = follow_edges(at, lost)
        edges = {tuple(e) for e in s["edges"] if e[0] not in ambiguous}
        want_edges = {e for e in want_edges if e[0] not in ambiguous}
        if edges != want_edges:
            fail(f"{label}: who follows whom {sorted(edges)}, computed {sorted(want_edges)}")
        any_edges = any_edges or bool(want_edges)
        any_drawn_edges = any_drawn_edges or s["edges_drawn"] > 0
        if s["edges_drawn"] > len(s["edges"]):
            fail(f"{label}: {s['edges_drawn']} edges drawn, {len(s['edges'])} exist")
    # A run that exercises nothing would make the comparison vacuous.
    if not any_distance:
        fail("no sampled time has a threat: the distance chart was not compared")
    if not any_edges or not any_drawn_edges:
        fail("no sampled time has a robot following another: the hierarchy edges were not compared or not drawn")
    if len(alphas) < 3:
        fail(f"alpha_A takes only {sorted(alphas)} at the sampled times: nothing to compare")
    if problems:
        return 1
    print(f"charts match the run directory at {len(samples)} sampled times "
          f"({sum(len(s['values']) for s in samples)} robot values per chart, cursor within {CURSOR_TOL_PX} px)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
