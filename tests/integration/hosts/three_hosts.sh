#!/usr/bin/env bash
# Networked hosts: three hosts as network namespaces joined by a bridge (the bridge sits in
# a fourth, "switch" namespace: no address or link is added outside the namespaces). Host 1 runs
# the world and the observer, hosts 2 and 3 split the 13 agents, as one swarm manifest says
# (checked by shoal-manifest; each host runs deploy/hosts/launch-host.sh --manifest F --host hI),
# over UDPv4 only (shared memory off, so every sample crosses the
# virtual network). The trajectories must be byte-identical to the single-host lock-step run.
#   three_hosts.sh multicast   simple discovery over multicast
#   three_hosts.sh server      Fast DDS Discovery Server on host 1; multicast switched off on every
#                              link (so only the server can make them meet)
#   three_hosts.sh peers       unicast initial peers (the three addresses), multicast off
# With SHOAL_HOSTS_SECURE=1 every process also runs with DDS-Security (multicast and peers only:
# fast-discovery-server has no identity, and secure clients refuse an unauthenticated server).
# Every namespace and link made here is removed, pass or fail; no process outlives the test.
set -euo pipefail
mode=${1:?usage: three_hosts.sh multicast|server|peers}
[[ $mode == multicast || $mode == server || $mode == peers ]] || { echo "mode must be multicast, server or peers" >&2; exit 2; }
secure=${SHOAL_HOSTS_SECURE:-0}
TEST_NAME=hosts_$mode$([[ $secure == 1 ]] && echo _secure || true)
[[ $secure == 0 || $mode != server ]] || { echo "secure runs need multicast or peers" >&2; exit 2; }

: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"
source "$SHOAL_SOURCE/tests/integration/lib.sh"
source "$SHOAL_SOURCE/deploy/lib/netns.sh"
fail() { echo "FAIL [$TEST_NAME]: $*" >&2; exit 1; }
pass() { echo "ok   [$TEST_NAME]: $*"; }

((EUID == 0)) || fail "needs root for ip netns (CI runs as root)"
command -v ip >/dev/null || fail "ip (iproute2) is required"
command -v jq >/dev/null || fail "jq is required"
for b in shoal-world shoal-agent shoal-observer shoal-manifest; do [[ -x $SHOAL_BIN/$b ]] || fail "$SHOAL_BIN/$b is not built"; done
[[ $mode == multicast ]] || command -v fast-discovery-server >/dev/null || fail "fast-discovery-server (fastdds-tools) is required"
if [[ $secure == 1 ]]; then
  for b in shoal-world shoal-agent shoal-observer; do
    "$SHOAL_BIN/$b" --help 2>&1 | grep -q -- '--secure' || fail "$b has no --secure option (needed for DDS-Security)"
  done
fi

scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
work=$(mktemp -d "${TMPDIR:-/tmp}/shoal-$TEST_NAME.XXXXXX")
tag=s$$                       # namespace and link names of this test only
sw=$tag-sw
hosts=("$tag-h1" "$tag-h2" "$tag-h3")
subnet=10.$((RANDOM % 200 + 20)).$((RANDOM % 250)).
launcher_pids=()

cleanup() {
  local pid
  for pid in "${launcher_pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${launcher_pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  shoal_netns_cleanup "$tag" || echo "WARNING [$TEST_NAME]: namespaces or links of $tag remain" >&2
  [[ ${KEEP_WORK:-0} == 1 ]] && echo "work directory kept: $work" >&2 || rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# --- reference: the single-host lock-step run
shoal_alloc_domain domain || fail "no free DDS domain id"
SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --domain "$domain" --out "$work/single" \
  >"$work/single.log" 2>&1 || { tail -20 "$work/single.log" >&2; fail "the single-host reference run failed"; }
pass "single-host lock-step reference run ($(jq .steps "$work/single/world.json") steps)"

# --- the network: switch namespace with a bridge, one veth pair per host
shoal_netns_switch "$tag" || fail "cannot make the switch namespace $sw"
for i in 1 2 3; do
  shoal_netns_host "$tag" "h$i" "$i" "${subnet}$i" "$([[ $mode == multicast ]] && echo on || echo off)" \
    || fail "cannot make host namespace $tag-h$i"
done
pass "three hosts ${subnet}1-3 on a bridge (namespaces $tag-*), multicast $([[ $mode != multicast ]] && echo off || echo on)"

if [[ $secure == 1 ]]; then
  # Each host gets only its own identities, as an operator would hand them out.
  "$SHOAL_SOURCE/deploy/security/make-credentials.sh" 13 "$work/creds" >/dev/null || fail "make-credentials.sh failed"
  bundle="$SHOAL_SOURCE/deploy/security/bundle-for-host.sh"
  "$bundle" "$work/creds" "$work/bundle-h1" world observer >/dev/null || fail "bundle for host 1 failed"
  "$bundle" "$work/creds" "$work/bundle-h2" agent_1-7 >/dev/null || fail "bundle for host 2 failed"
  "$bundle" "$work/creds" "$work/bundle-h3" agent_8-13 >/dev/null || fail "bundle for host 3 failed"
fi

# --- the swarm manifest: every host starts its share from this one file
manifest=$work/swarm.yaml
security_of() { [[ $secure == 1 ]] && echo ", security: bundle-h$1" || true; }  # relative to the manifest
{
  echo "domain: $domain"
  echo "scenario: $scenario"
  if [[ $mode == server ]]; then
    echo "discovery: {mode: server, server: h1, port: 11811}"
  else
    echo "discovery: {mode: $mode}"
  fi
  echo "hosts:"
  echo "  - {name: h1, address: ${subnet}1, roles: [world, observer]$(security_of 1)}"
  echo "  - {name: h2, address: ${subnet}2, roles: [agents], agents: 1-7$(security_of 2)}"
  echo "  - {name: h3, address: ${subnet}3, roles: [agents], agents: 8-13$(security_of 3)}"
} >"$manifest"
"$SHOAL_BIN/shoal-manifest" check "$manifest" >"$work/manifest-check.log" 2>&1 \
  || { cat "$work/manifest-check.log" >&2; fail "shoal-manifest check refused the test's manifest"; }
pass "manifest: $(cat "$work/manifest-check.log")"

host_run() {  # host_run I ARGS...: host I's share of the manifest, in its namespace, in the background
  local i=$1
  shift
  ip netns exec "${hosts[$((i - 1))]}" "$SHOAL_SOURCE/deploy/hosts/launch-host.sh" --manifest "$manifest" --host "h$i" \
    --bin "$SHOAL_BIN" --out "$work/h$i" "$@" >"$work/h$i.log" 2>&1 &
  launcher_pids+=($!)
}
t0=$(date +%s.%N)
host_run 1 --start-timeout 60
host_run 2
host_run 3

rc_all=0
for i in 1 2 3; do
  rc=0
  wait "${launcher_pids[$((i - 1))]}" || rc=$?
  if ((rc != 0)); then
    rc_all=1
    echo "--- host $i (exit $rc):" >&2
    tail -n 15 "$work/h$i.log" >&2
  fi
done
launcher_pids=()
t1=$(date +%s.%N)
((rc_all == 0)) || fail "a host's processes failed (logs in $work/h*/logs; KEEP_WORK=1 keeps them)"
pass "all three hosts' processes exited 0 (launch wall $(echo "$t1 - $t0" | bc -l | cut -c1-5) s)"
# Each host wrote the discovery profile of the manifest's mode; all the same, UDPv4 only.
grep -q '<useBuiltinTransports>false</useBuiltinTransports>' "$work/h1/qos-manifest.xml" || fail "profile keeps the builtin transports"
for i in 2 3; do
  cmp -s "$work/h1/qos-manifest.xml" "$work/h$i/qos-manifest.xml" || fail "host $i wrote another discovery profile than host 1"
done

# The samples really crossed the virtual network (not /dev/shm, which the namespaces share): the
# bridge ports of the agent hosts carried at least one datagram per agent and step.
steps=$(jq .steps "$work/h1/world.json")
for i in 2 3; do
  sent=$(shoal_netns_port_packets "$tag" "$i" tx)
  agents=$((i == 2 ? 7 : 6))
  ((sent >= steps * agents)) || fail "only $sent packets reached host $i for $steps steps of $agents agents"
  pass "host $i received $sent packets over the bridge ($steps steps x $agents agents)"
done
[[ -s $work/h1/trajectories.csv ]] || fail "the observer on host 1 wrote no trajectories.csv"
cmp "$work/single/trajectories.csv" "$work/h1/trajectories.csv" ||
  fail "three-host trajectories.csv differs from the single-host run's"
pass "three-host trajectories.csv is byte-identical to the single-host lock-step run's"
# The observer's host ended with the run's summary (the agent hosts have none to print).
s1=$work/h1/summary.json
grep -qxF "shoal run: $(jq -r .scenario "$s1") ($(jq -r .method "$s1")), $(jq -r .steps "$s1") steps, ended by $(jq -r .end_reason "$s1")" \
  "$work/h1.log" || fail "host 1 did not end with the run's summary: $(tail -n 3 "$work/h1.log")"
grep -qxF "  lost members     $(jq -r .lost_members "$s1")" "$work/h1.log" || fail "host 1's summary has no lost members line"
grep -q "^shoal run: " "$work/h2.log" "$work/h3.log" && fail "an agent host printed a run summary"
pass "host 1 ended with the run's summary, the agent hosts printed none"
jq -r '"measure [\($m)]: start barrier \(.start_wait_s * 1000 | round / 1000) s, \(.steps) steps at \(.steps_per_s | round) steps/s (single host: \($s | tonumber | round) steps/s)"' \
  --arg m "$mode" --arg s "$(jq .steps_per_s "$work/single/world.json")" "$work/h1/world.json"
