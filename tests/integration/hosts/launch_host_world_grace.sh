#!/usr/bin/env bash
# deploy/hosts/launch-host.sh --world-grace S: how long that host's observer and agents wait for a
# world they heard and then cannot hear (its participant dropped once the 4 s DDS lease runs out)
# before giving up (exit 1); without it they give up at once. Real time (--realtime, rate 1), six
# robots of static.yaml made to run 20 s (end_after_escape 1000), UDPv4 only, five network
# namespaces on a bridge (deploy/lib/netns.sh; the bridge in the fifth):
#   h1  the world
#   h2  --world-grace 3   an observer and agents 1-2
#   h3  (no grace)        an observer and agents 3-4
#   h4  --world-grace 60  an observer and agents 5-6
# At step 20 the world's bridge port goes down: every host loses the world at the same moment.
#   - h3 gives up once the lease runs out: its agents log "the world vanished", its observer ends
#     the record as world_lost; launch-host.sh exits 1. Nothing waits.
#   - h2 waits: its processes log "waiting up to 3.0 s" when the lease runs out and give up 3 s
#     later (the grace counts from the lease running out, not from the cut); exits 1, world_lost.
#   - the port comes back once h2 and h3 have ended: h4, still within its grace, hears the world
#     again, its agents rejoin, the run ends normally and launch-host.sh exits 0, its observer's
#     record complete (world_link.json: one outage, no gap).
# The times (cut -> lease run out, lease run out -> given up, link back -> world heard again) are
# printed as MEASURED lines. Also, without a network: the grace does not apply to a world never
# heard (an agent still gives up after --start-timeout), and a grace that is no number is refused.
# Namespaces are named shwg<PID>-*; every process is started here and stopped by PID; all is
# removed on exit, pass or fail.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"
source "$here/../lib.sh"
source "$SHOAL_SOURCE/deploy/lib/netns.sh"
((EUID == 0)) || shoal_fail "needs root for ip netns (CI runs as root)"
command -v ip > /dev/null || shoal_fail "ip (iproute2) is required"
command -v jq > /dev/null || shoal_fail "jq is required"
shoal_require_bins shoal-world shoal-agent shoal-observer

grace_short=3 grace_long=60 lease_ms=4000
dir=$(shoal_test_dir hosts-launch-host-world-grace)
tag=shwg$$
cleanup() {
  local rc=$?
  shoal_stop_tracked 5
  shoal_netns_cleanup "$tag" || rc=1
  [[ ${KEEP_WORK:-0} == 1 || $rc != 0 ]] && echo "work directory kept: $dir" >&2 || rm -rf "$dir"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
launch_host=$SHOAL_SOURCE/deploy/hosts/launch-host.sh

ms_now() { date +%s%3N; }
log_ms() {  # epoch ms of the first line of FILE matching REGEX (the logs carry HH:MM:SS.mmm of today)
  local line
  line=$(grep -Em1 -- "$2" "$1") || return 1
  date -d "$(date +%F) ${line:1:12}" +%s%3N
}
wait_exit() {  # the exit code of PID, 124 after SECONDS
  local deadline=$((SECONDS + $2))
  while shoal_alive "$1"; do
    ((SECONDS < deadline)) || return 124
    sleep 0.1
  done
  wait "$1"
}

# --- without a network: a bad grace is refused; a world never heard is not waited for
rc=0
"$launch_host" --roles agents --agents 1 --domain "$domain" --bin "$SHOAL_BIN" --out "$dir/bad" --world-grace soon \
  > /dev/null 2> "$dir/bad.err" || rc=$?
((rc == 2)) || shoal_fail "--world-grace soon: launch-host.sh exited $rc, not 2 (bad argument)"
grep -q -- "--world-grace" "$dir/bad.err" || shoal_fail "--world-grace soon: the error does not name the option: $(cat "$dir/bad.err")"
[[ ! -e $dir/bad/logs/agent-1.log ]] || shoal_fail "--world-grace soon: an agent was started anyway"
t0=$(ms_now)
"$launch_host" --roles agents --agents 1 --domain "$domain" --bin "$SHOAL_BIN" --out "$dir/no-world" \
  --world-grace "$grace_long" --start-timeout 2 > /dev/null 2> "$dir/no-world.err" &
pid=$!
shoal_track $pid
rc=0
wait_exit $pid 30 || rc=$?
waited=$(($(ms_now) - t0))
((rc == 1)) || shoal_fail "an agent with no world exited $rc, not 1"
grep -q "no view from the world within 2.0 s" "$dir/no-world/logs/agent-1.log" \
  || shoal_fail "the agent with no world did not give up on its start timeout: $(tail -2 "$dir/no-world/logs/agent-1.log")"
((waited < 1000 * grace_long / 2)) || shoal_fail "an agent waited $waited ms for a world it never heard: the grace applied"
shoal_log "MEASURED no world, --world-grace $grace_long --start-timeout 2: the agent gave up after $waited ms"
shoal_pass "a grace that is no number is refused (exit 2); a world never heard is not waited for (start timeout 2 s)"

# --- the network
scenario=$dir/six-20s.yaml
awk '/^robots:/ {print; r = 1; next} r && /^  - \{id: ([7-9]|1[0-9]),/ {next} {r = r && /^  - /; print}' \
  "$SHOAL_SOURCE/deploy/scenarios/static.yaml" |
  sed -e 's/^end_after_escape: .*/end_after_escape: 1000/' -e 's/^t_max: .*/t_max: 20/' > "$scenario"
(($("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error | wc -l) == 6)) \
  || shoal_fail "could not cut the scenario to six robots"
grep -q '^t_max: 20$' "$scenario" && grep -q '^end_after_escape: 1000$' "$scenario" || shoal_fail "could not set the run's length"
subnet=10.$((RANDOM % 200 + 20)).$((RANDOM % 250)).
shoal_netns_switch "$tag" || shoal_fail "cannot create the switch namespace $tag-sw"
for i in 1 2 3 4; do
  shoal_netns_host "$tag" "h$i" "$i" "${subnet}$i" on || shoal_fail "cannot create host namespace $tag-h$i"
done

declare -A launcher=()
on_host() {  # on_host I ARGS...: host I's launch-host.sh in its namespace, in the background; files in $dir/hI
  local i=$1
  shift
  ip netns exec "$tag-h$i" "$launch_host" --domain "$domain" --bin "$SHOAL_BIN" --transport udp --out "$dir/h$i" "$@" \
    > "$dir/h$i.out" 2> "$dir/h$i.err" &
  launcher[h$i]=$!
  shoal_track $!
}
on_host 2 --roles observer,agents --agents 1-2 --world-grace "$grace_short"
on_host 3 --roles observer,agents --agents 3-4
on_host 4 --roles observer,agents --agents 5-6 --world-grace "$grace_long"
on_host 1 --roles world --scenario "$scenario" --realtime --rate 1 --step-timeout 1 --start-timeout 60

rows() { local n; n=$(wc -l 2> /dev/null < "$1/trajectories.csv") || n=1; echo $((n > 0 ? n - 1 : 0)); }
deadline=$((SECONDS + 60))
until (($(rows "$dir/h4") >= 6 * 20)); do
  ((SECONDS < deadline)) || shoal_fail "the run did not reach step 20 (logs in $dir/h*/logs)"
  sleep 0.05
done
for h in h2 h3; do (($(rows "$dir/$h") >= 6 * 10)) || shoal_fail "$h's observer is not recording"; done
cut_ms=$(ms_now)
ip -n "$tag-sw" link set p1 down
shoal_log "the world's host cut off at step ~$(($(rows "$dir/h4") / 6))"

rc=0
wait_exit "${launcher[h3]}" 30 || rc=$?
((rc == 1)) || shoal_fail "h3 (no grace): launch-host.sh exited $rc, not 1"
rc=0
wait_exit "${launcher[h2]}" 30 || rc=$?
((rc == 1)) || shoal_fail "h2 (grace $grace_short s): launch-host.sh exited $rc, not 1"
ip -n "$tag-sw" link set p1 up
up_ms=$(ms_now)
shoal_log "the world's host back after $((up_ms - cut_ms)) ms"
rc=0
wait_exit "${launcher[h4]}" 60 || rc=$?
((rc == 0)) || { tail -5 "$dir/h4.err" >&2; shoal_fail "h4 (grace $grace_long s): launch-host.sh exited $rc, not 0"; }
rc=0
wait_exit "${launcher[h1]}" 30 || rc=$?
((rc == 0)) || { tail -5 "$dir/h1.err" >&2; shoal_fail "h1 (the world): launch-host.sh exited $rc"; }
shoal_assert_no_leftovers "$domain"

# h3, no grace: every process gave up when the lease ran out, none waited.
worst_h3=0
for p in agent-3 agent-4 observer; do
  log=$dir/h3/logs/$p.log
  ! grep -q "waiting up to" "$log" || shoal_fail "h3 (no grace): $p waited for the world"
done
for p in agent-3 agent-4; do
  t=$(log_ms "$dir/h3/logs/$p.log" "the world vanished before the end of the run") || shoal_fail "h3: $p did not say the world vanished"
  ((t - cut_ms > worst_h3)) && worst_h3=$((t - cut_ms))
done
t=$(log_ms "$dir/h3/logs/observer.log" "the world vanished after") || shoal_fail "h3: the observer did not say the world vanished"
((t - cut_ms > worst_h3)) && worst_h3=$((t - cut_ms))
# Not before the lease ran out (the links were up until the cut), not long after.
((worst_h3 >= lease_ms / 2 && worst_h3 <= lease_ms + 4000)) || shoal_fail "h3 gave up $worst_h3 ms after the cut (lease $lease_ms ms)"
jq -e '.complete == false and .end_reason == "world_lost"' "$dir/h3/summary.json" > /dev/null \
  || shoal_fail "h3's summary: $(jq -c '{complete, end_reason}' "$dir/h3/summary.json")"
shoal_log "MEASURED no grace (h3): cut -> given up <= $worst_h3 ms (observer and agents 3-4)"

# h2, grace 3 s: each process waited the grace from the lease running out, then gave up.
unheard_min=999999 unheard_max=0 waited_min=999999 waited_max=0
for p in agent-1 agent-2 observer; do
  log=$dir/h2/logs/$p.log
  if [[ $p == observer ]]; then
    wait_re="the world is unheard after step [0-9]+: waiting up to $grace_short.0 s"
    gave_re="the world vanished after .*unheard for the whole grace of $grace_short.0 s"
  else
    wait_re="the world is unheard: waiting up to $grace_short.0 s"
    gave_re="the world did not come back within $grace_short.0 s"
  fi
  a=$(log_ms "$log" "$wait_re") || shoal_fail "h2: $p did not wait for the world: $(grep -E 'warn|error' "$log" | tail -3)"
  b=$(log_ms "$log" "$gave_re") || shoal_fail "h2: $p did not give up after its grace: $(tail -3 "$log")"
  u=$((a - cut_ms)) w=$((b - a))
  ((u < unheard_min)) && unheard_min=$u
  ((u > unheard_max)) && unheard_max=$u
  ((w < waited_min)) && waited_min=$w
  ((w > waited_max)) && waited_max=$w
done
((unheard_min >= lease_ms / 2)) || shoal_fail "h2 noticed the world gone $unheard_min ms after the cut, before the lease ($lease_ms ms) could run out"
# The lower bound has slack: the observer logs its "waiting" line from its main thread, after the
# moment it counts from (49 ms late once at load average 26).
((waited_min >= 1000 * grace_short - 500 && waited_max <= 1000 * grace_short + 2000)) \
  || shoal_fail "h2 waited $waited_min-$waited_max ms for the world, not its grace of $grace_short s"
jq -e '.complete == false and .end_reason == "world_lost"' "$dir/h2/summary.json" > /dev/null \
  || shoal_fail "h2's summary: $(jq -c '{complete, end_reason}' "$dir/h2/summary.json")"
jq -e '.complete == false and (.outages | length) == 1 and .outages[0].away_s == null' "$dir/h2/world_link.json" > /dev/null \
  || shoal_fail "h2's world_link.json: $(jq -c . "$dir/h2/world_link.json")"
shoal_log "MEASURED grace $grace_short s (h2): cut -> lease run out $unheard_min-$unheard_max ms; lease run out -> given up $waited_min-$waited_max ms (observer and agents 1-2)"

# h4, grace 60 s: waited, heard the world again, finished the run.
back_max=0
for p in agent-5 agent-6; do
  log=$dir/h4/logs/$p.log
  grep -q "the world is unheard: waiting up to $grace_long.0 s" "$log" || shoal_fail "h4: $p never lost the world (the cut did not reach it)"
  t=$(log_ms "$log" "the world is back after") || shoal_fail "h4: $p never heard the world again"
  ((t - up_ms > back_max)) && back_max=$((t - up_ms))
done
grep -q "the world is unheard after step [0-9]*: waiting up to $grace_long.0 s" "$dir/h4/logs/observer.log" \
  || shoal_fail "h4: the observer never lost the world"
steps=$(jq .steps "$dir/h1/world.json")
jq -e '.complete == true' "$dir/h4/summary.json" > /dev/null || shoal_fail "h4's summary says the record is not complete"
(($(rows "$dir/h4") == 6 * steps)) || shoal_fail "h4's observer recorded $(rows "$dir/h4") rows for $steps steps of 6 robots"
jq -e '.complete == true and .gaps == [] and (.outages | length) == 1 and .outages[0].away_s > 0' "$dir/h4/world_link.json" > /dev/null \
  || shoal_fail "h4's world_link.json: $(jq -c . "$dir/h4/world_link.json")"
jq -e '[.losses[] | select(.robot == 5 or .robot == 6) | .rejoined_step != null] | length == 2 and all' "$dir/h1/world.json" > /dev/null \
  || shoal_fail "the world: agents 5-6 did not rejoin: $(jq -c .losses "$dir/h1/world.json")"
shoal_log "MEASURED grace $grace_long s (h4): link back -> world heard again <= $back_max ms (agents 5-6); the outage in world_link.json: $(jq -c '.outages[0] | {away_s, last_step_before, caught_up_at_step}' "$dir/h4/world_link.json")"
shoal_pass "the world cut off at one moment: h3 (no grace) gave up at once, h2 after its $grace_short s grace," \
  "h4 (grace $grace_long s) waited, heard it again and completed the run ($steps steps)"
