#!/usr/bin/env bash
# What an outsider learns about roles, in a secure run across two hosts (network namespaces on a
# bridge in a third; h1: world and observer, h2: agents 1-4), seen two ways:
#   - on the network: a passive sniffer (sniff.py) on h2's bridge port, reading every datagram;
#   - in DDS: shoal-audit on h1 without credentials, listing the participant names it discovers.
# Control run: role names (shoal-agent-<id>, ...) and role subjects (CN=agent_<id>): both
# outsiders must see them (so the probes can see a role). Anonymous run: --participant-name
# anonymous in the three programs and make-credentials.sh --anonymous-subjects: neither the
# participant names nor the certificate subjects on the wire or in discovery may name a role or a
# robot id; the run must still complete and its trajectories equal the control's (lock-step).
# What still shows (the topic names inside the permissions documents the handshake carries) is
# printed as MEASURED, not asserted away.
# Also: secure processes keep off shared memory by default (no /dev/shm/fastrtps_* mapped), while
# the plain audit, with Fast DDS's default transports, maps it (the control of that check).
# Namespaces are named shnf<PID>-*, removed on exit; every process is stopped by PID.
set -uo pipefail
here=$(dirname "$0")
: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"
source "$here/../lib.sh"
((EUID == 0)) || shoal_fail "needs root for ip netns and the sniffer (CI runs as root)"
for c in ip jq python3 openssl; do command -v $c > /dev/null || shoal_fail "$c is required"; done
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-audit
"$SHOAL_BIN/shoal-agent" --help | grep -q -- --participant-name || shoal_fail "shoal-agent has no --participant-name"

dir=$(shoal_test_dir security-metadata)
tag=shnf$$
sw=$tag-sw
hosts=("$tag-h1" "$tag-h2")
subnet=10.$((RANDOM % 200 + 20)).$((RANDOM % 250)).
trap 'shoal_test_netns_cleanup "$dir" "$tag" "${hosts[@]}" "$sw"' EXIT
trap 'exit 130' INT TERM
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"

shoal_test_bridge_hosts "$sw" "$subnet" "${hosts[@]}"

# Four robots of the static scenario (a short secure start).
scenario=$dir/four.yaml
awk '/^robots:/ {print; r = 1; next} r && /^  - \{id: [5-9],|^  - \{id: 1[0-9],/ {next} {r = r && /^  - /; print}' \
  "$SHOAL_SOURCE/deploy/scenarios/static.yaml" > "$scenario"
(($("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error | wc -l) == 4)) \
  || shoal_fail "could not cut the scenario to four robots"

role_needles=(shoal-agent- shoal-world shoal-observer CN=agent_ CN=world CN=observer)
declare -A pid_of=()
# secure_run NAME CREDS [PROGRAM ARGS...]: one lock-step run, sniffed and audited.
secure_run() {
  local name=$1 creds=$2 run=$dir/$1 id
  shift 2
  mkdir -p "$run/logs"
  rm -f "$run.stop"
  ip netns exec "$sw" python3 "$here/sniff.py" p2 "$run.stop" "$run/sniff.json" "${role_needles[@]}" rt/shoal/ \
    2> "$run/logs/sniff.log" &
  pid_of[sniff]=$!
  shoal_track $!
  sleep 0.5
  ip netns exec "${hosts[0]}" "$SHOAL_BIN/shoal-observer" --out "$run" --domain "$domain" --secure "$creds" "$@" \
    > "$run/logs/observer.log" 2>&1 &
  pid_of[observer]=$!
  shoal_track $!
  for id in 1 2 3 4; do
    ip netns exec "${hosts[1]}" "$SHOAL_BIN/shoal-agent" --id "$id" --domain "$domain" --secure "$creds" "$@" \
      > "$run/logs/agent-$id.log" 2>&1 &
    pid_of[agent-$id]=$!
    shoal_track $!
  done
  ip netns exec "${hosts[0]}" "$SHOAL_BIN/shoal-world" --scenario "$scenario" --out "$run" --domain "$domain" \
    --secure "$creds" --start-timeout 90 "$@" > "$run/logs/world.log" 2>&1 &
  pid_of[world]=$!
  shoal_track $!
  # The outsider in DDS: no credentials, Fast DDS's default transports (SHM + UDP).
  ip netns exec "${hosts[0]}" "$SHOAL_BIN/shoal-audit" --domain "$domain" --allow-unknown --timeout 20 --settle 4 \
    --json "$run/audit.json" > "$run/logs/audit.out" 2> "$run/logs/audit.log" &
  pid_of[audit]=$!
  shoal_track $!
  # Shared memory: which of the run's processes map a Fast DDS segment, sampled while they run.
  : > "$run/shm-users"
  local k p
  for k in $(seq 40); do
    for p in world observer agent-1 audit; do
      grep -q "/dev/shm/fastrtps_" "/proc/${pid_of[$p]}/maps" 2> /dev/null && echo "$p" >> "$run/shm-users"
    done
    sleep 0.25
  done
  local rc deadline=$((SECONDS + 240))
  for p in world observer agent-1 agent-2 agent-3 agent-4; do
    rc=0
    while shoal_alive "${pid_of[$p]}"; do
      # A hang fails here, with its logs, not at ctest's timeout without them
      ((SECONDS < deadline)) || { tail -5 "$run/logs/$p.log" >&2; shoal_fail "$name: $p still runs 240 s after the start"; }
      sleep 0.2
    done
    wait "${pid_of[$p]}" || rc=$?
    ((rc == 0)) || { tail -5 "$run/logs/$p.log" >&2; shoal_fail "$name: $p exited $rc"; }
  done
  wait "${pid_of[audit]}" 2> /dev/null
  touch "$run.stop"
  wait "${pid_of[sniff]}" || shoal_fail "$name: the sniffer failed: $(cat "$run/logs/sniff.log")"
  jq -e '.complete == true' "$run/summary.json" > /dev/null || shoal_fail "$name: the run is not complete"
  [[ -s $run/audit.json ]] || shoal_fail "$name: the audit wrote nothing: $(tail -3 "$run/logs/audit.log")"
  (($(jq .datagrams "$run/sniff.json") > 100)) || shoal_fail "$name: the sniffer saw $(jq .datagrams "$run/sniff.json") datagrams"
}

"$SHOAL_SOURCE/deploy/security/make-credentials.sh" 4 "$dir/creds-roles" > /dev/null || shoal_fail "make-credentials.sh failed"
"$SHOAL_SOURCE/deploy/security/make-credentials.sh" --anonymous-subjects 4 "$dir/creds-anon" > /dev/null \
  || shoal_fail "make-credentials.sh --anonymous-subjects failed"

# --- control: role names and subjects are visible to both outsiders
secure_run control "$dir/creds-roles"
c=$dir/control
jq -e '.needles["shoal-agent-"] > 0 and .needles["CN=agent_"] > 0' "$c/sniff.json" > /dev/null \
  || shoal_fail "control: the sniffer did not see the role names: $(jq -c .needles "$c/sniff.json")"
(($(jq '[.participants[].name | select(startswith("shoal-agent-"))] | length' "$c/audit.json") == 4)) \
  || shoal_fail "control: the audit did not see the four agents by name: $(jq -c '[.participants[].name]' "$c/audit.json")"
shoal_pass "control: on the wire $(jq -c .needles "$c/sniff.json"); in DDS $(jq -c '[.participants[].name] | sort' "$c/audit.json")"

# --- anonymous: nothing names a role
secure_run anonymous "$dir/creds-anon" --participant-name anonymous
a=$dir/anonymous
jq -e '[.needles | to_entries[] | select(.key != "rt/shoal/") | .value] | all(. == 0)' "$a/sniff.json" > /dev/null \
  || shoal_fail "anonymous: a role shows on the wire: $(jq -c .needles "$a/sniff.json")"
names=$(jq -r '.participants[].name' "$a/audit.json" | grep -v '^shoal-audit$' || true)
(($(wc -l <<< "$names") >= 6)) || shoal_fail "anonymous: the audit saw only: $(echo $names)"
bad=$(grep -Ei 'world|observer|agent|shoal|[^0-9a-f]' <<< "$(sed 's/^p//' <<< "$names")" || true)
[[ -z $bad ]] || shoal_fail "anonymous: participant names reveal something: $(echo $bad)"
(($(sort -u <<< "$names" | wc -l) == $(wc -l <<< "$names"))) || shoal_fail "anonymous: two participants share a name"
cmp "$c/trajectories.csv" "$a/trajectories.csv" || shoal_fail "anonymous: trajectories differ from the control run's"
shoal_pass "anonymous: no role name or subject on the wire, names in DDS $(echo $names | tr ' ' ','), same trajectories"
shoal_log "MEASURED what still shows on the wire (anonymous run): $(jq -c '{datagrams, rt_shoal_datagrams: .needles["rt/shoal/"], strings: [.strings[] | select(.text | test("rt/")) | .text][0:4]}' "$a/sniff.json")"

# --- shared memory: secure processes keep off it by default; the plain audit maps it
for r in control anonymous; do
  users=$(sort -u "$dir/$r/shm-users" | tr '\n' ' ')
  grep -qx audit "$dir/$r/shm-users" || shoal_fail "$r: the plain audit mapped no /dev/shm segment, so the check sees nothing"
  ! grep -Eqx 'world|observer|agent-1' "$dir/$r/shm-users" || shoal_fail "$r: a secure process mapped /dev/shm: $users"
done
shoal_pass "secure processes mapped no /dev/shm/fastrtps_* segment (the plain audit did)"
