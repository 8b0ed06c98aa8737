#!/usr/bin/env bash
# make-profile.sh MODE OUT [options]: a Fast DDS XML profile file for running shoal across hosts.
# It is deploy/qos/shoal.xml (all of shoal's QoS, unchanged) with the participant profile
# "shoal_participant" set to UDPv4 only (no shared memory, so every sample crosses the network,
# and no surprise when two hosts share a /dev/shm) and to one of three ways of finding peers:
#
#   multicast   simple discovery over IP multicast (239.255.0.1): nothing to configure
#   peers       no multicast: unicast announcements to a fixed list of host addresses
#               (--peers IP,IP,...; include every host running shoal processes, this one too)
#   server      no multicast: Fast DDS Discovery Server (`fastdds discovery`, fastdds-tools) at
#               --server IP[:PORT] (default port 11811); run it with launch-host.sh --roles server
#               --server A,B: redundant servers, the first with id 0, the second id 1 (--server-id),
#               ...; every participant talks to all of them, so any one of them is enough
#
# Options:
#   --peers IP,...        peers mode: the hosts' addresses
#   --server IP[:PORT],.. server mode: where the discovery servers listen (the i-th has id i)
#   --interface IP        use only this local interface (multi-homed hosts); repeatable
#   --max-per-host N      peers mode: participants on one host to reach (default 64; each one
#                         has its own port, and Fast DDS only tries the first N)
#   --base FILE           profile file to extend (default: deploy/qos/shoal.xml)
# Give every process on every host the same OUT through --qos (launch-host.sh --qos OUT).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die() { echo "make-profile: $*" >&2; exit 2; }

mode="" out="" peers="" server="" base=$here/../qos/shoal.xml max_per_host=64 interfaces=()
# An installed tree has the profiles at share/shoal/qos, beside share/shoal/deploy.
[[ -f $base ]] || base=$here/../../qos/shoal.xml
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --peers) peers=${2:?--peers needs addresses}; shift ;;
    --server) server=${2:?--server needs IP[:PORT]}; shift ;;
    --interface) interfaces+=("${2:?--interface needs an address}"); shift ;;
    --max-per-host) max_per_host=${2:?--max-per-host needs a number}; shift ;;
    --base) base=${2:?--base needs a file}; shift ;;
    -*) die "unknown option $1 (see --help)" ;;
    *) if [[ -z $mode ]]; then mode=$1; elif [[ -z $out ]]; then out=$1; else die "unexpected argument $1"; fi ;;
  esac
  shift
done
[[ -n $mode && -n $out ]] || { usage >&2; exit 2; }
[[ -f $base ]] || die "base profile $base does not exist"
[[ $max_per_host =~ ^[1-9][0-9]*$ ]] || die "--max-per-host must be a positive integer"
ipv4='^([0-9]{1,3}\.){3}[0-9]{1,3}$'
case $mode in
  multicast) ;;
  peers)
    [[ -n $peers ]] || die "peers mode needs --peers IP,IP,..."
    IFS=, read -r -a peer_list <<<"$peers"
    for p in "${peer_list[@]}"; do [[ $p =~ $ipv4 ]] || die "--peers: '$p' is not an IPv4 address"; done ;;
  server)
    [[ -n $server ]] || die "server mode needs --server IP[:PORT]"
    IFS=, read -r -a server_list <<<"$server"
    servers=""  # "IP:PORT IP:PORT ...", the i-th being server id i
    for one in "${server_list[@]}"; do
      server_ip=${one%%:*}
      server_port=11811
      [[ $one == *:* ]] && server_port=${one##*:}
      [[ $server_ip =~ $ipv4 ]] || die "--server: '$server_ip' is not an IPv4 address"
      [[ $server_port =~ ^[0-9]+$ ]] && ((server_port < 65536)) || die "--server: port '$server_port' is not a port number"
      servers+="${servers:+ }$server_ip:$server_port"
    done
    ((${#server_list[@]} <= 256)) || die "--server: at most 256 servers" ;;
  *) die "MODE must be multicast, peers or server" ;;
esac
for i in "${interfaces[@]}"; do [[ $i =~ $ipv4 ]] || die "--interface: '$i' is not an IPv4 address"; done
command -v python3 >/dev/null || die "python3 is required"

MODE=$mode PEERS=$peers SERVERS=${servers:-} MAX_PER_HOST=$max_per_host \
INTERFACES="${interfaces[*]}" python3 - "$base" "$out" <<'EOF'
import os, re, sys
import xml.etree.ElementTree as ET

NS = "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"
ET.register_namespace("", NS)
q = lambda tag: f"{{{NS}}}{tag}"
base, out = sys.argv[1], sys.argv[2]
mode = os.environ["MODE"]

# Comments go: Fast DDS's parser accepts "--" inside them, expat does not.
with open(base) as f:
    source = re.sub(r"<!--.*?-->", "", f.read(), flags=re.S)
tree = ET.ElementTree(ET.fromstring(source))
profiles = tree.getroot().find(q("profiles"))
participant = None if profiles is None else next(
    (p for p in profiles.findall(q("participant")) if p.get("profile_name") == "shoal_participant"), None)
if participant is None:
    sys.exit(f"make-profile: {base} has no <profiles><participant profile_name=\"shoal_participant\">")

def child(parent, tag, first=False):
    e = parent.find(q(tag))
    if e is None:
        e = ET.Element(q(tag))
        parent.insert(0, e) if first else parent.append(e)
    return e

def text(parent, tag, value):
    e = ET.SubElement(parent, q(tag))
    e.text = str(value)
    return e

# UDPv4 only. Transport descriptors must precede the profiles that name them.
descriptors = child(profiles, "transport_descriptors", first=True)
d = ET.SubElement(descriptors, q("transport_descriptor"))
text(d, "transport_id", "shoal_udp")
text(d, "type", "UDPv4")
text(d, "maxInitialPeersRange", os.environ["MAX_PER_HOST"])
if os.environ["INTERFACES"].split():
    wl = ET.SubElement(d, q("interfaceWhiteList"))
    for ip in os.environ["INTERFACES"].split():
        text(wl, "address", ip)
rtps = child(participant, "rtps")
for tag in ("userTransports", "useBuiltinTransports"):
    old = rtps.find(q(tag))
    if old is not None:
        rtps.remove(old)
ut = ET.Element(q("userTransports"))
text(ut, "transport_id", "shoal_udp")
rtps.insert(0, ut)
ub = ET.Element(q("useBuiltinTransports"))
ub.text = "false"
rtps.insert(1, ub)

builtin = child(rtps, "builtin")
if mode == "peers":
    peers = ET.SubElement(builtin, q("initialPeersList"))
    for ip in os.environ["PEERS"].split(","):
        udp = ET.SubElement(ET.SubElement(peers, q("locator")), q("udpv4"))
        text(udp, "address", ip)
elif mode == "server":
    disc = child(builtin, "discovery_config", first=True)
    proto = ET.Element(q("discoveryProtocol"))
    proto.text = "CLIENT"
    disc.insert(0, proto)
    servers = ET.Element(q("discoveryServersList"))
    disc.insert(1, servers)
    # The GUID prefix of `fastdds discovery -i N`: the third octet is the server id.
    for n, address in enumerate(os.environ["SERVERS"].split()):
        ip, port = address.split(":")
        remote = ET.SubElement(servers, q("RemoteServer"), prefix=f"44.53.{n:02x}.5f.45.50.52.4f.53.49.4d.41")
        locators = ET.SubElement(remote, q("metatrafficUnicastLocatorList"))
        udp = ET.SubElement(ET.SubElement(locators, q("locator")), q("udpv4"))
        text(udp, "address", ip)
        text(udp, "port", port)

ET.indent(tree, space="  ")
header = (f"<!-- Written by deploy/hosts/make-profile.sh ({mode}) from {os.path.basename(base)}: "
          "shoal's QoS, UDPv4 only, " +
          {"multicast": "multicast discovery", "peers": "unicast initial peers, no multicast",
           "server": "Fast DDS Discovery Server client, no multicast"}[mode] + ". -->\n")
with open(out, "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8" ?>\n' + header)
    tree.write(f, encoding="unicode")
    f.write("\n")
EOF
echo "make-profile: wrote $out ($mode)"
