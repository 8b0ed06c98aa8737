# Simulated hosts on one machine: network namespaces on a bridge. Used by the networked-hosts
# tests (tests/integration/hosts/) and by deploy/scaleout.sh. Source it; it defines functions only.
# Needs root and iproute2. Everything is named after a TAG the caller chooses (unique to it):
# the switch namespace TAG-sw holds bridge br0, each host is namespace TAG-NAME with eth0, whose
# veth peer is pI on the bridge. No address or link is added outside the namespaces.
#
#   shoal_netns_switch TAG                     the switch namespace and its bridge
#   shoal_netns_host TAG NAME I ADDRESS MCAST  host namespace TAG-NAME, ADDRESS/24 on eth0, its
#                                              bridge port pI; MCAST on: multicast route via eth0,
#                                              off: multicast switched off on the link
#   shoal_netns_port_packets TAG I DIR         packets the bridge port of host I sent (tx: towards
#                                              the host) or received (rx: from the host)
#   shoal_netns_cleanup TAG                    SIGKILL whatever still runs in TAG-*, delete the
#                                              namespaces; returns 1 (and says so) if any remain

shoal_netns_switch() {
  local sw=$1-sw
  ip netns add "$sw" || return 1
  ip -n "$sw" link set lo up &&
    ip -n "$sw" link add br0 type bridge &&
    ip -n "$sw" link set br0 up
}

shoal_netns_host() {
  local tag=$1 name=$2 i=$3 address=$4 mcast=$5
  local ns=$tag-$name sw=$tag-sw
  ip netns add "$ns" || return 1
  ip -n "$ns" link set lo up &&
    ip -n "$ns" link add eth0 type veth peer name "p$i" netns "$sw" &&
    ip -n "$sw" link set "p$i" master br0 &&
    ip -n "$sw" link set "p$i" up &&
    ip -n "$ns" addr add "$address/24" dev eth0 &&
    ip -n "$ns" link set eth0 up || return 1
  if [[ $mcast == on ]]; then
    ip -n "$ns" route add 224.0.0.0/4 dev eth0
  else
    ip -n "$ns" link set eth0 multicast off
  fi
}

shoal_netns_port_packets() {
  ip -n "$1-sw" -s -j link show "p$2" | jq ".[0].stats64.$3.packets"
}

# The namespaces of TAG: "TAG-" followed by a name (ip netns list may add " (id: N)").
shoal_netns_of() {
  ip netns list 2>/dev/null | awk -v p="$1-" 'index($1, p) == 1 {print $1}'
}

shoal_netns_cleanup() {
  local tag=$1 ns pid
  # Whatever still runs inside our namespaces is ours: stop it by PID before removing them.
  for ns in $(shoal_netns_of "$tag"); do
    for pid in $(ip netns pids "$ns" 2>/dev/null); do kill -KILL "$pid" 2>/dev/null || true; done
  done
  for ns in $(shoal_netns_of "$tag"); do
    for _ in 1 2 3 4 5 6 7 8 9 10; do
      [[ -z $(ip netns pids "$ns" 2>/dev/null) ]] && break
      sleep 0.2
    done
    ip netns del "$ns" 2>/dev/null || true
  done
  local left
  left=$(shoal_netns_of "$tag" | wc -l)
  if ((left)); then
    echo "WARNING: $left network namespaces named $tag-* could not be removed" >&2
    return 1
  fi
  if ip link show 2>/dev/null | grep -q "$tag"; then
    echo "WARNING: links named $tag* remain" >&2
    return 1
  fi
  return 0
}
