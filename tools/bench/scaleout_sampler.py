#!/usr/bin/env python3
"""Samples a scaled-out run on simulated hosts (deploy/scaleout.sh) until a stop file appears.

Every --period seconds (default 0.05: the stepping phase of a small run lasts a second or less),
one JSON line: the wall-clock time and, for each host (a network
namespace, named by one process that runs in it), its UDP datagram counters (/proc/PID/net/snmp,
the namespace's whole stack, loopback included) and its eth0 packet counters (/proc/PID/net/dev,
what crossed the virtual wire). Every --pss-period seconds it adds the datagrams each UDP socket dropped (by local
port, /proc/PID/net/udp: a full receive buffer) and the PSS of every shoal process of
the domain (/proc/PID/smaps_rollup, as smem reports it), by role. One process, no forks: at 1024
agents the sampler must not be what loads the machine.
"""
import argparse
import json
import os
import sys
import time


def snmp_counters(pid):
    """UDP datagrams in and out, and the losses: receive-buffer overflows, other UDP input errors,
    IP datagrams whose fragments could not be reassembled."""
    rows = {}
    with open(f"/proc/{pid}/net/snmp") as f:
        for line in f:
            proto, _, rest = line.partition(":")
            rows.setdefault(proto, []).append(rest.split())
    udp = dict(zip(rows["Udp"][0], (int(v) for v in rows["Udp"][1])))
    ip = dict(zip(rows["Ip"][0], (int(v) for v in rows["Ip"][1])))
    return {"udp_in": udp["InDatagrams"], "udp_out": udp["OutDatagrams"], "udp_rcvbuf_errors": udp["RcvbufErrors"],
            "udp_in_errors": udp["InErrors"], "ip_reasm_fails": ip["ReasmFails"]}


def socket_drops(pid):
    """{local UDP port: datagrams dropped} of the namespace's sockets that dropped any."""
    drops = {}
    with open(f"/proc/{pid}/net/udp") as f:
        next(f)
        for line in f:
            v = line.split()
            if int(v[-1]) > 0:
                port = str(int(v[1].split(":")[1], 16))
                drops[port] = drops.get(port, 0) + int(v[-1])
    return drops


def eth0_packets(pid):
    with open(f"/proc/{pid}/net/dev") as f:
        for line in f:
            name, _, rest = line.partition(":")
            if name.strip() == "eth0":
                v = rest.split()
                return int(v[1]), int(v[9])  # rx packets, tx packets
    return 0, 0


def role_of(cmdline, domain):
    """The shoal role of a process of this domain, or None."""
    if len(cmdline) < 1:
        return None
    prog = os.path.basename(cmdline[0])
    if prog == "fast-discovery-server":
        return "server"
    if prog not in ("shoal-agent", "shoal-world", "shoal-observer"):
        return None
    try:
        if cmdline[cmdline.index("--domain") + 1] != domain:
            return None
    except (ValueError, IndexError):
        return None
    return prog.removeprefix("shoal-")


def pss_by_role(domain):
    roles = {}
    for entry in os.scandir("/proc"):
        if not entry.name.isdigit():
            continue
        try:
            with open(f"/proc/{entry.name}/cmdline", "rb") as f:
                cmdline = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
            role = role_of(cmdline, domain)
            if role is None:
                continue
            with open(f"/proc/{entry.name}/smaps_rollup") as f:
                pss = next(int(line.split()[1]) for line in f if line.startswith("Pss:"))
            with open(f"/proc/{entry.name}/status") as f:
                threads = next(int(line.split()[1]) for line in f if line.startswith("Threads:"))
        except (OSError, StopIteration):
            continue  # ended meanwhile
        r = roles.setdefault(role, {"count": 0, "pss_kb": 0, "threads": 0})
        r["count"] += 1
        r["pss_kb"] += pss
        r["threads"] += threads
    return roles


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--host", action="append", default=[], metavar="NAME=PID",
                    help="a host and one process running in its namespace (repeatable)")
    ap.add_argument("--domain", required=True, help="DDS domain of the run's processes")
    ap.add_argument("--out", required=True, help="JSON lines file to append to")
    ap.add_argument("--stop", required=True, help="sampling ends when this file exists")
    ap.add_argument("--period", type=float, default=0.05)
    ap.add_argument("--pss-period", type=float, default=3.0, help="seconds between PSS samples")
    a = ap.parse_args()
    hosts = []
    for h in a.host:
        name, _, pid = h.partition("=")
        if not pid.isdigit():
            sys.exit(f"scaleout_sampler: --host {h}: expected NAME=PID")
        hosts.append((name, pid))
    next_pss = 0.0
    with open(a.out, "a") as out:
        while not os.path.exists(a.stop):
            sample = {"t": time.time(), "hosts": {}}
            for name, pid in hosts:
                try:
                    counters = snmp_counters(pid)
                    counters["eth0_rx"], counters["eth0_tx"] = eth0_packets(pid)
                except OSError:
                    continue  # that host's anchor process ended
                sample["hosts"][name] = counters
            if sample["t"] >= next_pss:
                sample["socket_drops"] = {}
                for name, pid in hosts:
                    try:
                        sample["socket_drops"][name] = socket_drops(pid)
                    except OSError:
                        pass
                sample["pss"] = pss_by_role(a.domain)
                sample["pss_t_end"] = time.time()
                next_pss = sample["t"] + a.pss_period
            out.write(json.dumps(sample) + "\n")
            out.flush()
            time.sleep(a.period)


if __name__ == "__main__":
    main()
