#!/usr/bin/env python3
"""Checks what shoal-dynamic-reader decoded during a run (test dds_dynamic_types).

The reader knew the types only from discovery. Its samples must be plausible on
their own (robot_id of the topic, step >= 0, time_s = step * dt, the scenario's
arena, every position finite and inside it, one robot state per robot of the
scenario) and equal to what the observer recorded with the compiled types
(trajectories.csv: every robot's x, y, heading, speed of that step, exactly).
usage: check_dynamic_reader.py READER_OUTPUT RUN_DIR ROBOTS AGENT_ID
"""
import csv
import json
import math
import os
import sys

SENSOR, STATE = "rt/shoal/agent_{}/sensor", "rt/shoal/world/state"
SENSOR_TYPE, STATE_TYPE = "shoal_msgs::msg::dds_::SensorView_", "shoal_msgs::msg::dds_::WorldState_"


def inside(x, y, arena):
    return math.isfinite(x) and math.isfinite(y) and 0 <= x <= arena["width"] and 0 <= y <= arena["height"]


def main(output, run_dir, robots, agent_id):
    lines = [json.loads(line) for line in open(output) if line.strip()]
    info = json.load(open(os.path.join(run_dir, "run_info.json")))
    arena, dt = {"width": info["arena_width"], "height": info["arena_height"]}, info["dt_s"]
    sensor = SENSOR.format(agent_id)
    truth = {}  # (step, id) -> row
    for row in csv.DictReader(open(os.path.join(run_dir, "trajectories.csv"))):
        truth[(round(float(row["t"]) / dt), int(row["id"]))] = row

    errors = []
    types = {l["topic"]: l for l in lines if "members" in l}
    for topic, name, fields in ((sensor, SENSOR_TYPE, {"robot_id", "step", "arena", "self", "robots"}),
                                (STATE, STATE_TYPE, {"step", "time_s", "robots", "escaped"})):
        if topic not in types:
            errors.append(f"{topic}: no type discovered")
            continue
        if types[topic]["type"] != name:
            errors.append(f"{topic}: type {types[topic]['type']}, expected {name}")
        missing = fields - {m["name"] for m in types[topic]["members"]}
        if missing:
            errors.append(f"{topic}: the discovered type lacks {sorted(missing)}")

    views = [l["sample"] for l in lines if l.get("topic") == sensor and "sample" in l]
    states = [l["sample"] for l in lines if l.get("topic") == STATE and "sample" in l]
    if not views:
        errors.append(f"{sensor}: no SensorView decoded")
    if not states:
        errors.append(f"{STATE}: no WorldState decoded")
    for v in views:
        where = f"SensorView step {v.get('step')}"
        if v["robot_id"] != agent_id:
            errors.append(f"{where}: robot_id {v['robot_id']} on the topic of agent {agent_id}")
        if v["step"] < 0 or v["kind"] not in ("VIEW_STEP", "VIEW_END"):
            errors.append(f"{where}: step {v['step']}, kind {v['kind']}")
        if v["arena"] != {"width": arena["width"], "height": arena["height"]}:
            errors.append(f"{where}: arena {v['arena']}, the scenario's is {arena}")
        if v["kind"] == "VIEW_STEP":
            if not inside(v["self"]["x"], v["self"]["y"], arena):
                errors.append(f"{where}: own position {v['self']} outside the arena")
            row = truth.get((v["step"], agent_id))
            if row is None or (float(row["x"]), float(row["y"])) != (v["self"]["x"], v["self"]["y"]):
                errors.append(f"{where}: own position {v['self']} is not the recorded {row and (row['x'], row['y'])}")
    compared = 0
    for s in states:
        where = f"WorldState step {s.get('step')}"
        if s["step"] < 0 or abs(s["time_s"] - s["step"] * dt) > 1e-9:
            errors.append(f"{where}: time_s {s['time_s']}")
        if len(s["robots"]) != robots:
            errors.append(f"{where}: {len(s['robots'])} robots, the scenario has {robots}")
        for r in s["robots"]:
            if not inside(r["x"], r["y"], arena):
                errors.append(f"{where}: robot {r['id']} at ({r['x']}, {r['y']}) outside the arena")
            row = truth.get((s["step"], r["id"]))
            if row is None:
                errors.append(f"{where}: robot {r['id']} not in trajectories.csv")
                continue
            recorded = tuple(float(row[k]) for k in ("x", "y", "heading", "speed"))
            if recorded != (r["x"], r["y"], r["heading"], r["speed"]):
                errors.append(f"{where}: robot {r['id']} decoded {r}, recorded {recorded}")
            compared += 1

    for e in errors[:20]:
        print("FAIL", e)
    if errors:
        return 1
    first = states[0]["robots"][0]
    print(f"{len(views)} SensorView(s) of agent {agent_id} (first step {views[0]['step']}, "
          f"{len(views[0]['robots'])} robots sensed), {len(states)} WorldState(s) of {robots} robots "
          f"(first step {states[0]['step']}, robot {first['id']} at ({first['x']}, {first['y']})); "
          f"{compared} robot states equal to trajectories.csv")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])))
