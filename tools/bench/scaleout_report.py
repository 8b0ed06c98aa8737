#!/usr/bin/env python3
"""The figures of a scaled-out run on simulated hosts (deploy/scaleout.sh): start-up time,
lock-step steps/s, PSS per agent process, and datagrams per step on each host.

Datagram counts are taken over the stepping phase only: the sampled counters are interpolated
linearly to the moment stepping began and the moment it ended (world.json), so discovery before the
run and the end markers after it are left out; what remains is the steady traffic of a step
(views, commands, world state, heartbeats, lease announcements).
"""
import argparse
import json
import sys


def at(samples, host, key, t):
    """The counter KEY of HOST at time T, interpolated between the samples around it."""
    pts = [(s["t"], s["hosts"][host][key]) for s in samples if host in s["hosts"]]
    if len(pts) < 2 or t < pts[0][0] or t > pts[-1][0]:
        return None
    for (t0, v0), (t1, v1) in zip(pts, pts[1:]):
        if t0 <= t <= t1:
            return v0 + (v1 - v0) * ((t - t0) / (t1 - t0) if t1 > t0 else 0.0)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", required=True)
    ap.add_argument("--world", required=True, help="the run's world.json")
    ap.add_argument("--launch-epoch", type=float, required=True, help="when the first process was launched")
    ap.add_argument("--host", action="append", default=[], metavar="NAME=AGENTS",
                    help="a host and how many agents it ran (repeatable)")
    ap.add_argument("--setup", required=True, help="JSON object of the run's settings, copied to the report")
    ap.add_argument("--json", required=True, help="report file to write")
    a = ap.parse_args()

    with open(a.world) as f:
        world = json.load(f)
    with open(a.samples) as f:
        samples = [json.loads(line) for line in f if line.strip()]
    steps = world["steps"]
    began = world["stepping_began_epoch_s"]
    ended = began + world["run_wall_s"]
    report = {
        "schema": "shoal.scaleout/1",
        "setup": json.loads(a.setup),
        "steps": steps,
        "reason": world["reason"],
        "steps_per_s": world["steps_per_s"],
        "startup_s": began - a.launch_epoch,
        "world_start_wait_s": world["start_wait_s"],
        "resent_views": world["resent_views"],
        "missing_commands": world["missing_commands"],
        "lost_robots": len(world["lost_robots"]),
        "hosts": {},
    }
    for h in a.host:
        name, _, agents = h.partition("=")
        row = {"agents": int(agents)}
        for key in ("udp_in", "udp_out", "eth0_rx", "eth0_tx"):
            v0, v1 = at(samples, name, key, began), at(samples, name, key, ended)
            row[f"{key}_per_step"] = None if v0 is None or v1 is None or steps == 0 else (v1 - v0) / steps
        # Losses over the whole run, start-up included.
        mine = [s["hosts"][name] for s in samples if name in s["hosts"]]
        for key in ("udp_rcvbuf_errors", "udp_in_errors", "ip_reasm_fails"):
            row[key] = mine[-1][key] - mine[0][key] if mine else None
        report["hosts"][name] = row
    # PSS: the sample with the most agents alive during stepping (all of them, normally).
    during = [s for s in samples if "pss" in s and began <= s["t"] and s["pss_t_end"] <= ended]
    if not during:  # a run too short to be sampled while stepping: the last sample before its end
        during = [s for s in samples if "pss" in s and s["t"] <= ended][-1:]
    if during:
        best = max(during, key=lambda s: (s["pss"].get("agent", {}).get("count", 0), s["t"]))
        roles = best["pss"]
        report["pss_sampled_at_s"] = best["t"] - a.launch_epoch
        report["pss"] = {
            role: {"count": r["count"], "total_mb": r["pss_kb"] / 1024, "per_process_mb": r["pss_kb"] / 1024 / r["count"],
                   "threads_per_process": r["threads"] / r["count"]}
            for role, r in roles.items() if r["count"]
        }
    with open(a.json, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")

    print(f"scaleout: {report['setup']['agents']} agents on {report['setup']['agent_hosts']} hosts, "
          f"{report['setup']['servers']} discovery server(s): {steps} steps ({report['reason']})")
    print(f"  start-up (first launch -> stepping)  {report['startup_s']:.1f} s")
    print(f"  lock-step                            {report['steps_per_s']:.2f} steps/s")
    for role, r in report.get("pss", {}).items():
        print(f"  PSS {role:<8} x {r['count']:<5}          {r['per_process_mb']:.2f} MB each, {r['total_mb']:.0f} MB in all, "
              f"{r['threads_per_process']:.1f} threads each")
    for name, row in report["hosts"].items():
        cells = ", ".join(f"{k.removesuffix('_per_step')} {v:.1f}" for k, v in row.items()
                          if k.endswith("_per_step") and v is not None)
        losses = ", ".join(f"{k} {row[k]}" for k in ("udp_rcvbuf_errors", "udp_in_errors", "ip_reasm_fails") if row.get(k))
        cells += f"; losses over the run: {losses}" if losses else ""
        print(f"  per step, host {name} ({row['agents']} agents): {cells or 'not sampled'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
