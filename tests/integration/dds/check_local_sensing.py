#!/usr/bin/env python3
"""Checks --record-views files against the run's ground truth (test 4).

For every view an agent received: its own pose is its true pose at that step;
every robot it sensed was really there and within R_s; every sensed obstacle
boundary segment and threat within R_s (threats only once appeared); and no robot within R_s
was withheld. Prints counts; exits 1 on the first kind of violation found.
usage: check_local_sensing.py RUN_DIR VIEWS_DIR
"""
import csv
import glob
import json
import math
import os
import sys

EPS = 1e-9


def main(run_dir, views_dir):
    info = json.load(open(os.path.join(run_dir, "run_info.json")))
    r_s, dt = info["sensing_range"], info["dt_s"]
    appear = [t["appear_at_s"] for t in info["threats"]]
    truth = {}  # (step, id) -> (x, y)
    for row in csv.DictReader(open(os.path.join(run_dir, "trajectories.csv"))):
        truth[(round(float(row["t"]) / dt), int(row["id"]))] = (float(row["x"]), float(row["y"]))
    steps = {k for k, _ in truth}

    errors, counts = [], {"view": 0, "robot": 0, "obstacle": 0, "threat": 0}
    files = sorted(glob.glob(os.path.join(views_dir, "agent-*.csv")))
    if len(files) != len(info["robot_ids"]):
        errors.append(f"{len(files)} view files for {len(info['robot_ids'])} robots")
    for path in files:
        views = {}
        for row in csv.DictReader(open(path)):
            views.setdefault(int(row["step"]), []).append(row)
        for step, rows in views.items():
            me = int(rows[0]["robot_id"])
            sx, sy = float(rows[0]["self_x"]), float(rows[0]["self_y"])
            if step not in steps:
                continue  # the last view is sensed but never advanced
            counts["view"] += 1
            if truth.get((step, me)) != (sx, sy):
                errors.append(f"agent {me} step {step}: own pose {(sx, sy)} is not {truth.get((step, me))}")
            sensed = set()
            for r in rows:
                kind, x, y = r["kind"], float(r["x"]), float(r["y"])
                d = math.hypot(x - sx, y - sy)
                if kind == "robot":
                    other = int(r["other_id"])
                    sensed.add(other)
                    counts["robot"] += 1
                    if truth.get((step, other)) != (x, y):
                        errors.append(f"agent {me} step {step}: robot {other} at {(x, y)}, truly {truth.get((step, other))}")
                    if d > r_s + EPS:
                        errors.append(f"agent {me} step {step}: robot {other} sensed at {d:.3f} m > R_s")
                elif kind == "obstacle":  # a boundary segment: both ends within R_s
                    counts["obstacle"] += 1
                    d1 = math.hypot(float(r["x1"]) - sx, float(r["y1"]) - sy)
                    if max(d, d1) > r_s + 1e-6:
                        errors.append(f"agent {me} step {step}: obstacle segment end at {max(d, d1):.3f} m > R_s")
                elif kind == "threat":
                    counts["threat"] += 1
                    if d > r_s + EPS:
                        errors.append(f"agent {me} step {step}: threat sensed at {d:.3f} m > R_s")
                    if not any(a <= float(r["time_s"]) + EPS for a in appear):
                        errors.append(f"agent {me} step {step}: a threat sensed before any appeared")
            for other in info["robot_ids"]:
                if other == me or (step, other) not in truth:
                    continue
                ox, oy = truth[(step, other)]
                d = math.hypot(ox - sx, oy - sy)
                if d < r_s - 1e-6 and other not in sensed:
                    errors.append(f"agent {me} step {step}: robot {other} at {d:.3f} m was not sensed")
    print(json.dumps(counts))
    for e in errors[:20]:
        print("VIOLATION", e)
    if counts["view"] == 0 or counts["robot"] == 0 or counts["threat"] == 0:
        errors.append(f"too little was checked: {counts}")
        print("VIOLATION", errors[-1])
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
