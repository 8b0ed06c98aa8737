#!/usr/bin/env python3
"""A passive outsider on a network link: captures every UDP datagram crossing INTERFACE (a bridge port:
what goes to and comes from the host behind it) until
STOPFILE exists, and writes, as JSON, how many datagrams held each needle (byte strings), plus the
printable strings of 6+ characters found around the needles "rt/" and "CN=" (what an observer of
the wire reads without any key).

    sniff.py INTERFACE STOPFILE OUT.json NEEDLE...

Needs CAP_NET_RAW (root); run it inside the namespace that holds INTERFACE."""
import json
import os
import re
import select
import socket
import sys

ETH_P_ALL = 0x0003


def main() -> int:
    if len(sys.argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    interface, stopfile, out = sys.argv[1:4]
    needles = [n.encode() for n in sys.argv[4:]]
    s = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(ETH_P_ALL))
    s.bind((interface, 0))
    counts = {n.decode(): 0 for n in needles}
    datagrams = 0
    udp_bytes = 0
    seen_strings = {}
    printable = re.compile(rb"[\x20-\x7e]{6,}")
    while not os.path.exists(stopfile):
        ready, _, _ = select.select([s], [], [], 0.2)
        if not ready:
            continue
        frame, _ = s.recvfrom(65535)  # both directions: each frame crosses one port once
        if len(frame) < 14 + 20 + 8 or frame[12:14] != b"\x08\x00":
            continue  # IPv4 only
        ihl = (frame[14] & 0x0F) * 4
        if frame[23] != 17:
            continue  # UDP only
        payload = frame[14 + ihl + 8:]
        datagrams += 1
        udp_bytes += len(payload)
        for n in needles:
            if n in payload:
                counts[n.decode()] += 1
        for m in printable.finditer(payload):
            text = m.group().decode()
            if "rt/" in text or "CN=" in text or "shoal" in text:
                seen_strings[text[:120]] = seen_strings.get(text[:120], 0) + 1
    top = sorted(seen_strings.items(), key=lambda kv: -kv[1])[:40]
    with open(out, "w") as f:
        json.dump({"datagrams": datagrams, "udp_bytes": udp_bytes, "needles": counts,
                   "strings": [{"text": t, "datagrams": c} for t, c in top]}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
