#!/usr/bin/env python3
"""CPU per lock-step step by process role, from a system-wide `perf record -a` of a run.

deploy/bench.sh --profile records each lock-step run (shoal's and the bare harness's) with
wall-clock time stamps (perf record -k CLOCK_REALTIME) and calls this with the recording, the
run's PID list ("PID NAME" lines), the stepping phase [from, from + seconds] and its steps, both
from the world's report. Only samples inside the stepping phase count. It prints one JSON object:
  {"world": ms, "agents": ms, "observer": ms, "discovery": ms, "other": ms, "idle": ms,
   "seconds": s, "samples": n, "agent_dsos": [[dso, share], ...], "world_dsos": [...]}
where each ms is CPU milliseconds per step (samples / frequency / steps), "other" is every
process not in the list (other users of the machine) and "idle" is the idle task.
"""
import argparse
import json
import os
import re
import subprocess
import sys

ROLE_OF_NAME = [
    (re.compile(r"(^|-)agent(-|$)"), "agents"),
    (re.compile(r"world"), "world"),
    (re.compile(r"observer"), "observer"),
    (re.compile(r"discovery"), "discovery"),
]


def role(name):
    for pattern, r in ROLE_OF_NAME:
        if pattern.search(name):
            return r
    return "other"


SAMPLE = re.compile(r"^\s*(\d+)\s+(\d+\.\d+):\s+[0-9a-f]+\s+\((.*)\)\s*$")


def samples_of(data, begin, end):
    """(process id, shared object) of every sample in [begin, end]: threads count for their process."""
    out = subprocess.run(["perf", "script", "-i", data, "-F", "pid,time,ip,dso"], capture_output=True, text=True,
                         check=True).stdout
    for line in out.splitlines():
        m = SAMPLE.match(line)
        if m and begin <= float(m.group(2)) <= end:
            yield m.group(1), os.path.basename(m.group(3)) or "?"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="perf.data of the window")
    ap.add_argument("--pids", required=True, help='file of "PID NAME" lines')
    ap.add_argument("--freq", type=float, required=True, help="perf record -F")
    ap.add_argument("--from", dest="begin", type=float, required=True, help="epoch s at step 0")
    ap.add_argument("--seconds", type=float, required=True, help="wall time of the steps")
    ap.add_argument("--steps", type=int, required=True, help="steps in that time")
    a = ap.parse_args()

    names = {}
    with open(a.pids) as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 2 and parts[0].isdigit():
                names[parts[0]] = parts[1]
    samples = {"world": 0, "agents": 0, "observer": 0, "discovery": 0, "other": 0, "idle": 0}
    dsos = {"agents": {}, "world": {}}
    for pid, dso in samples_of(a.data, a.begin, a.begin + a.seconds):
        r = "idle" if pid == "0" else role(names[pid]) if pid in names else "other"
        samples[r] += 1
        if r in dsos:
            dsos[r][dso] = dsos[r].get(dso, 0) + 1
    if a.steps <= 0 or sum(samples.values()) == 0:
        sys.exit("profile_classes: no steps or no samples in the stepping phase")
    result = {r: n / a.freq * 1000.0 / a.steps for r, n in samples.items()}
    result.update(seconds=a.seconds, samples=sum(samples.values()))
    for r, key in (("agents", "agent_dsos"), ("world", "world_dsos")):
        total = sum(dsos[r].values()) or 1
        top = sorted(dsos[r].items(), key=lambda kv: -kv[1])[:6]
        result[key] = [[d, n / total] for d, n in top]
    print(json.dumps(result))


if __name__ == "__main__":
    main()
