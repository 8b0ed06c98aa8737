#!/usr/bin/env bash
# A cut network link, and its repair, across hosts. Four hosts as network namespaces on a bridge
# (the bridge in a fifth, "switch" namespace; nothing is added outside them): h1 runs the world and
# a reference observer, h2 the observer under test, h3 agents 1-7, h4 agents 8-13; UDPv4 only
# (shared memory off, so every sample crosses the virtual network). The world and the observer
# need hosts of their own so that the observer's host can be partitioned from the world's.
#
#   link_cut.sh agents    h4's bridge port goes down mid-run for LINK_CUT_S (8 s, past the 4 s
#                         DDS lease) and comes back. Agents 8-13 must be declared lost (silence),
#                         must rejoin once the link is back, must exit 0 (--world-grace keeps them
#                         waiting for the world), and the observer's record must be complete and
#                         list the six loss spells with their rejoin times.
#   link_cut.sh observer  h2's port goes down for LINK_CUT_S: the observer (--world-grace) must
#                         wait, catch up from the world's history once healed, write a record
#                         byte-identical to the reference observer's, and say in world_link.json
#                         that the link was down (and that no step is missing).
#   link_cut.sh observer_outlasted
#                         h2's port stays down until the world has ended and exited: the
#                         observer (a grace of 10 s) must give up, exit 1, and say so: summary
#                         complete false, end_reason world_lost, world_link.json complete false
#                         with the gap from the first step it missed to the unknown end.
#
# Mode: real time (--realtime --rate 4). In lock-step the world waits for every command, so a
# cut agent host stalls the whole swarm until the step timeout and the loss says little about a
# moving swarm; real time is where a lost robot matters (it stops while the others move on), and
# it makes the run last long enough in wall time (about 30 s) for a cut of 8 s in the middle.
# The recovery times (cut -> lost declared, link back -> rejoined; observer catch-up) are printed
# as MEASURED lines.
#
# Namespaces and links are named shnf<PID>-*; every process is started here, tracked by PID and
# stopped by PID; everything is removed on exit, pass or fail.
set -uo pipefail
mode=${1:?usage: link_cut.sh agents|observer}
[[ $mode == agents || $mode == observer || $mode == observer_outlasted ]] ||
  { echo "link_cut.sh: mode must be agents, observer or observer_outlasted" >&2; exit 2; }
here=$(dirname "$0")
: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"
source "$here/../lib.sh"
((EUID == 0)) || shoal_fail "needs root for ip netns (CI runs as root)"
command -v ip > /dev/null || shoal_fail "ip (iproute2) is required"
command -v jq > /dev/null || shoal_fail "jq is required"
shoal_require_bins shoal-world shoal-agent shoal-observer

cut_s=${LINK_CUT_S:-8}
rate=4
grace_s=${LINK_CUT_GRACE:-60}  # LINK_CUT_GRACE=0: the behaviour without a grace (the test must fail)
[[ $mode == observer_outlasted ]] && grace_s=10
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
dir=$(shoal_test_dir "hosts-link-cut-$mode")
tag=shnf$$
sw=$tag-sw
hosts=("$tag-h1" "$tag-h2" "$tag-h3" "$tag-h4")
subnet=10.$((RANDOM % 200 + 20)).$((RANDOM % 250)).
declare -A pid_of=()

trap 'shoal_test_netns_cleanup "$dir" "$tag" "${hosts[@]}" "$sw"' EXIT
trap 'exit 130' INT TERM

shoal_alloc_domain domain || shoal_fail "no DDS domain id free"

# --- the network
shoal_test_bridge_hosts "$sw" "$subnet" "${hosts[@]}"
shoal_pass "four hosts ${subnet}1-4 on a bridge (namespaces $tag-*)"

on_host() {  # on_host I NAME LOG PROGRAM ARGS...: in host I's namespace, in the background, tracked
  local i=$1 name=$2 log=$3
  shift 3
  ip netns exec "${hosts[$((i - 1))]}" "$@" --domain "$domain" --transport udp >> "$log" 2>&1 &
  pid_of[$name]=$!
  shoal_track $!
}
mkdir -p "$dir/logs"
on_host 1 ref-observer "$dir/logs/ref-observer.log" "$SHOAL_BIN/shoal-observer" --out "$dir/ref"
on_host 2 observer "$dir/logs/observer.log" "$SHOAL_BIN/shoal-observer" --out "$dir/run" --world-grace "$grace_s"
for id in $("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error); do
  on_host $((id <= 7 ? 3 : 4)) "agent-$id" "$dir/logs/agent-$id.log" "$SHOAL_BIN/shoal-agent" --id "$id" --world-grace "$grace_s"
done
on_host 1 world "$dir/logs/world.log" "$SHOAL_BIN/shoal-world" --scenario "$scenario" --out "$dir/run" \
  --realtime --rate "$rate" --step-timeout 1 --start-timeout 60

rows() { local n; n=$(wc -l 2> /dev/null < "$1/trajectories.csv") || n=1; echo $((n > 0 ? n - 1 : 0)); }
wait_rows() {
  local deadline=$((SECONDS + $3))
  while ((SECONDS < deadline)); do
    (($(rows "$1") >= $2)) && return 0
    sleep 0.05
  done
  return 1
}
ms_now() { date +%s%3N; }
log_ms() {  # epoch ms of the first line of FILE matching REGEX (the logs carry HH:MM:SS.mmm of today)
  local line
  line=$(grep -Em1 -- "$2" "$1") || return 1
  date -d "$(date +%F) ${line:1:12}" +%s%3N
}
wait_log() {
  local deadline=$((SECONDS + $3))
  while ((SECONDS < deadline)); do
    grep -Eq -- "$2" "$1" 2> /dev/null && return 0
    sleep 0.05
  done
  return 1
}
wait_exit() {  # the exit code of PID, 124 after SECONDS
  local deadline=$((SECONDS + $2))
  while shoal_alive "$1"; do
    ((SECONDS < deadline)) || return 124
    sleep 0.1
  done
  wait "$1"
}

# Both observers record from the start: step 40 (1 s of wall time) is in.
wait_rows "$dir/ref" $((13 * 40)) 90 || shoal_fail "the run did not reach step 40 (logs in $dir/logs)"
port=$([[ $mode == agents ]] && echo p4 || echo p2)
cut_ms=$(ms_now)
ip -n "$sw" link set "$port" down
cut_step=$(($(rows "$dir/ref") / 13))
shoal_log "cut $port ($([[ $mode == agents ]] && echo "agents 8-13" || echo "the observer")'s host) at step ~$cut_step for $cut_s s"
if [[ $mode == observer_outlasted ]]; then
  # Down until the world has ended its run and exited: what the observer missed is gone.
  rc=0
  wait_exit "${pid_of[world]}" 180 || rc=$?
  ((rc == 0)) || shoal_fail "the world exited $rc"
  sleep 1
else
  sleep "$cut_s"
fi
ip -n "$sw" link set "$port" up
up_ms=$(ms_now)
shoal_log "link $port back after $(((up_ms - cut_ms))) ms"
if [[ $mode == observer_outlasted ]]; then
  rc=0
  wait_exit "${pid_of[observer]}" 60 || rc=$?
  ((rc == 1)) || shoal_fail "the observer cut off from the world's end exited $rc, not 1"
  for name in "${!pid_of[@]}"; do
    [[ $name == observer || $name == world ]] && continue
    rc=0
    wait_exit "${pid_of[$name]}" 60 || rc=$?
    ((rc == 0)) || shoal_fail "$name exited $rc"
  done
  steps=$(jq .steps "$dir/run/world.json")
  wl=$dir/run/world_link.json
  [[ -f $wl ]] || shoal_fail "the observer wrote no world_link.json"
  jq -e '.complete == false and (.gaps | length) == 1 and .gaps[0].to_step == null
      and .gaps[0].from_step == .last_step + 1 and (.outages | length) == 1 and .outages[0].away_s == null' "$wl" > /dev/null \
    || shoal_fail "world_link.json: $(jq -c . "$wl")"
  jq -e '.complete == false and .end_reason == "world_lost"' "$dir/run/summary.json" > /dev/null \
    || shoal_fail "summary.json: $(jq -c '{complete, end_reason}' "$dir/run/summary.json")"
  last=$(jq .last_step "$wl")
  (($(rows "$dir/run") == 13 * (last + 1))) || shoal_fail "the record does not hold exactly steps 0-$last"
  ((last + 1 < steps)) || shoal_fail "the observer has all $steps steps: the cut came too late"
  head -n $((13 * (last + 1) + 1)) "$dir/ref/trajectories.csv" | cmp - "$dir/run/trajectories.csv" \
    || shoal_fail "the record kept is not the reference's first $((last + 1)) steps"
  shoal_log "MEASURED observer_outlasted: kept steps 0-$last of $steps; gap $(jq -c .gaps "$wl")"
  shoal_pass "cut off from the world's end: the observer kept an exact prefix (steps 0-$last of $steps), exited 1," \
    "summary complete false (world_lost), world_link.json names the gap from step $((last + 1)) on"
  exit 0
fi
! grep -q "run over" "$dir/logs/world.log" || shoal_fail "the run ended during the cut: make it longer"

if [[ $mode == agents ]]; then
  for id in 8 9 10 11 12 13; do
    wait_log "$dir/logs/world.log" "agent $id (answered again|answers again): rejoined" 60 \
      || shoal_fail "agent $id never rejoined after the link came back"
  done
  worst_lost=0 worst_rejoin=0
  for id in 8 9 10 11 12 13; do
    lost_ms=$(log_ms "$dir/logs/world.log" "agent $id (sent no command|silent for)") || shoal_fail "agent $id was never declared lost"
    back_ms=$(log_ms "$dir/logs/world.log" "agent $id (answered again|answers again): rejoined")
    ((lost_ms - cut_ms > worst_lost)) && worst_lost=$((lost_ms - cut_ms))
    ((back_ms - up_ms > worst_rejoin)) && worst_rejoin=$((back_ms - up_ms))
    ((lost_ms >= cut_ms && lost_ms <= up_ms)) || shoal_fail "agent $id declared lost at $((lost_ms - cut_ms)) ms after the cut, not during it"
  done
  shoal_log "MEASURED agents: cut -> lost declared <= $worst_lost ms (step timeout 1 s); link back -> rejoined <= $worst_rejoin ms (all 6 agents)"
  # Bounds: lost within the silence limit plus slack; rejoined within the DDS rediscovery (lease
  # announcements every 1 s; the agents' participants were dropped after the 4 s lease) plus slack.
  ((worst_lost <= 1000 + 1500)) || shoal_fail "loss declared after $worst_lost ms (bound 2500 ms)"
  ((worst_rejoin <= 10000)) || shoal_fail "rejoin took $worst_rejoin ms after the link came back (bound 10 s)"
else
  wait_log "$dir/logs/observer.log" "the world is unheard after step" 30 \
    || shoal_fail "the observer never noticed the partition (the lease is 4 s, the cut $cut_s s)"
  wait_log "$dir/logs/observer.log" "the world is back after" 60 || shoal_fail "the observer never saw the world again"
  back_ms=$(log_ms "$dir/logs/observer.log" "the world is back after")
  # Caught up: the observer's record holds as many rows as the reference's did at the moment it was back.
  caught_ms=""
  deadline=$((SECONDS + 60))
  while ((SECONDS < deadline)); do
    if (($(rows "$dir/run") >= $(rows "$dir/ref") - 13 * 2)); then caught_ms=$(ms_now); break; fi
    sleep 0.05
  done
  [[ -n $caught_ms ]] || shoal_fail "the observer did not catch up within 60 s of the world's return"
  shoal_log "MEASURED observer: link back -> world rematched $((back_ms - up_ms)) ms; -> record caught up (within 2 steps of the reference) $((caught_ms - up_ms)) ms"
  ((caught_ms - up_ms <= 15000)) || shoal_fail "catch-up took $((caught_ms - up_ms)) ms (bound 15 s)"
fi

rc=0
wait_exit "${pid_of[world]}" 180 || rc=$?
((rc == 0)) || shoal_fail "the world exited $rc"
for name in "${!pid_of[@]}"; do
  rc=0
  wait_exit "${pid_of[$name]}" 60 || rc=$?
  ((rc == 0)) || { tail -5 "$dir/logs/$name.log" >&2; shoal_fail "$name exited $rc"; }
done
steps=$(jq .steps "$dir/run/world.json")
# The run went on past the link's return (dt 0.1 s: 10 steps per simulated second).
((steps > cut_step + 10 * rate * cut_s)) || shoal_fail "the run ended at step $steps, before the link was back"

# The record: every step, once, for every robot (both observers), and the same record twice.
for rec in ref run; do
  bad=$(awk -F, -v dt=0.1 'NR > 1 { k = int($1 / dt + 0.5); n[k]++ } END { for (k in n) if (n[k] != 13) { print k; exit } }' \
    "$dir/$rec/trajectories.csv")
  [[ -z $bad ]] || shoal_fail "$rec: step $bad has not 13 rows"
  (($(rows "$dir/$rec") == 13 * steps)) || shoal_fail "$rec: $(rows "$dir/$rec") rows for $steps steps of 13 robots"
  jq -e '.complete == true' "$dir/$rec/summary.json" > /dev/null || shoal_fail "$rec: summary says incomplete"
done
cmp "$dir/ref/trajectories.csv" "$dir/run/trajectories.csv" || shoal_fail "the observer's trajectories.csv differs from the reference observer's"
cmp "$dir/ref/events.csv" "$dir/run/events.csv" || shoal_fail "the observer's events.csv differs from the reference observer's"
shoal_pass "both records complete ($steps steps x 13 robots) and byte-identical"

if [[ $mode == agents ]]; then
  jq -e '.lost_robots == [] and .rejoins == 6 and (.losses | length) == 6
      and ([.losses[].robot] | sort) == [8,9,10,11,12,13] and all(.losses[]; .rejoined_step != null)' \
    "$dir/run/world.json" > /dev/null || shoal_fail "world.json: $(jq -c '{lost_robots, rejoins, losses}' "$dir/run/world.json")"
  jq -e '.agents_lost == [] and (.agent_losses | length) == 6 and all(.agent_losses[]; .rejoined_time_s > .lost_time_s)' \
    "$dir/run/summary.json" > /dev/null || shoal_fail "summary.json: $(jq -c '{agents_lost, agent_losses}' "$dir/run/summary.json")"
  for id in 8 13; do
    grep -q "agent_lost,$id," "$dir/run/events.csv" || shoal_fail "events.csv has no agent_lost for $id"
    grep -q "agent_rejoined,$id," "$dir/run/events.csv" || shoal_fail "events.csv has no agent_rejoined for $id"
  done
  # While lost, a robot stands still (rows hold the pose at the start of a step).
  l=$(jq '.losses[] | select(.robot == 8) | .lost_step' "$dir/run/world.json")
  r=$(jq '.losses[] | select(.robot == 8) | .rejoined_step' "$dir/run/world.json")
  still=$(awk -F, -v l="$l" -v r="$r" 'NR > 1 && $2 == 8 { k = int($1 / 0.1 + 0.5); if (k > l && k <= r) print $3","$4 }' \
    "$dir/run/trajectories.csv" | sort -u | wc -l)
  ((still == 1)) || shoal_fail "robot 8 moved while lost (steps $l-$r: $still positions)"
  [[ ! -e $dir/run/world_link.json ]] || shoal_fail "the observer, never cut off, wrote world_link.json: $(cat "$dir/run/world_link.json")"
  shoal_pass "agents 8-13 lost at steps $(jq -c '[.losses[].lost_step] | unique' "$dir/run/world.json")," \
    "rejoined at $(jq -c '[.losses[].rejoined_step] | unique' "$dir/run/world.json"); summary lists the six spells; all exited 0"
else
  wl=$dir/run/world_link.json
  [[ -f $wl ]] || shoal_fail "the observer wrote no world_link.json after a $cut_s s partition"
  jq -e '.complete == true and .gaps == [] and (.outages | length) == 1 and .outages[0].away_s > 3
      and .outages[0].caught_up_at_step > .outages[0].last_step_before' "$wl" > /dev/null \
    || shoal_fail "world_link.json: $(jq -c . "$wl")"
  [[ ! -e $dir/ref/world_link.json ]] || shoal_fail "the reference observer wrote world_link.json"
  jq -e '.losses == []' "$dir/run/world.json" > /dev/null || shoal_fail "an agent was lost: $(jq -c .losses "$dir/run/world.json")"
  shoal_log "MEASURED observer: $(jq -c '{away_s: .outages[0].away_s, last_step_before: .outages[0].last_step_before, caught_up_at_step: .outages[0].caught_up_at_step, repeats_dropped}' "$wl")"
  shoal_pass "the partitioned observer caught up: its record equals the reference's; world_link.json records the outage"
fi
