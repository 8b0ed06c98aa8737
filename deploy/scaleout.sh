#!/usr/bin/env bash
# A scaled-out lock-step run on simulated hosts: H agent hosts of A agent processes each, plus
# one host for the world, the observer and the Fast DDS Discovery Server, each host a network
# namespace on a bridge (deploy/lib/netns.sh), UDPv4 only, multicast off on every link. Each host
# runs its share with deploy/hosts/launch-host.sh, as a real machine would. Measures start-up time
# (first launch -> stepping), lock-step steps/s, PSS per agent process, and UDP datagrams per step
# on each host; checks that the run completed with every agent.
#
#   deploy/scaleout.sh [--hosts H] [--agents-per-host A] [--steps S] [--servers 1|2]
#       [--wave N] [--wave-pause S] [--start-timeout S] [--out DIR] [--bin DIR] [--method M]
#       [--automatic-ids] [--lease S] [--client-period S] [--agent-nice N]
#
#   --hosts H            agent hosts (default 8)
#   --agents-per-host A  agents on each (default 128): N = H x A robots
#   --steps S            lock-step steps to run (default 50, dt 0.1 s: t_max = S / 10 s)
#   --servers 2          a second, redundant discovery server on a host of its own; every
#                        participant is a client of both (default 1)
#   --wave N             each agent host starts its agents N at a time (default: 16 / H rounded up:
#                        about 16 agents a second in all)
#   --wave-pause S       seconds between waves (default 1)
#   --start-timeout S    how long the world waits for every agent (default 60 + N / 4)
#   --automatic-ids      let Fast DDS choose the participant ids (shows its cap: docs/scaleout.md)
#   --client-period S    how often a client repeats its announcement to the servers until they
#                        answer (default 2 s; Fast DDS: 450 ms)
#   --agent-nice N       the agent hosts' processes run at this nice value (default 19). The
#                        world's host and the servers stand for machines of their own; at equal
#                        priority 1024 agents left a discovery server about 1/1000 of the 2 cores
#                        here, and it dropped millions of datagrams
#   --lease S            participant lease duration (default 30 s; announced every S/6 s). shoal's
#                        4 s expired on a machine this overloaded: the world dropped agents it had
#                        matched while the rest were still starting
#
# The scenario: N robots at random (about 20 m^2 each, as the paper's 13) in an arena grown to
# hold them, one threat; the run lasts exactly S steps (no early end). Agent host I runs agents
# (I-1)A+1..IA with explicit participant ids 0..A-1 (automatic ids stop near 100 per host).
# Needs root (ip netns), iproute2, jq, python3 and fast-discovery-server (fastdds-tools).
# Writes DIR/scaleout.json (the figures), DIR/run (the run's files: trajectories.csv, world.json,
# summary.json), DIR/hI/logs (each host's process logs) and DIR/samples.jsonl (the raw counters).
# Namespaces are named shso<PID>-*; they and every process started here are removed on exit, pass
# or fail. Exit code: 0 when the run completed and every check passed, 1 otherwise, 2 on bad
# arguments.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/lib/processes.sh"
source "$here/lib/netns.sh"
source "$here/lib/scaled_scenario.sh"
usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die_usage() { echo "scaleout: $*" >&2; exit 2; }
fail() { shoal_log "scaleout: FAIL: $*"; exit 1; }

hosts=8 per_host=128 steps=50 servers=1 wave="" wave_pause=1 start_timeout="" out="" method=shoal ids=(--participant-ids 0) lease=30 client_period=2 agent_nice=19
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --hosts) hosts=${2:?--hosts needs a number}; shift ;;
    --agents-per-host) per_host=${2:?--agents-per-host needs a number}; shift ;;
    --steps) steps=${2:?--steps needs a number}; shift ;;
    --servers) servers=${2:?--servers needs 1 or 2}; shift ;;
    --wave) wave=${2:?--wave needs a number}; shift ;;
    --wave-pause) wave_pause=${2:?--wave-pause needs seconds}; shift ;;
    --start-timeout) start_timeout=${2:?--start-timeout needs seconds}; shift ;;
    --out) out=${2:?--out needs a directory}; shift ;;
    --bin) SHOAL_BIN=${2:?--bin needs a directory}; shift ;;
    --method) method=${2:?--method needs a name}; shift ;;
    --automatic-ids) ids=() ;;
    --lease) lease=${2:?--lease needs seconds}; shift ;;
    --client-period) client_period=${2:?--client-period needs seconds}; shift ;;
    --agent-nice) agent_nice=${2:?--agent-nice needs a number}; shift ;;
    *) die_usage "unknown argument $1 (see --help)" ;;
  esac
  shift
done
for v in hosts per_host steps lease client_period; do [[ ${!v} =~ ^[1-9][0-9]*$ ]] || die_usage "--${v//_/-} must be a positive integer"; done
((hosts <= 200)) || die_usage "--hosts: at most 200 (one /24)"
[[ $servers == 1 || $servers == 2 ]] || die_usage "--servers must be 1 or 2"
[[ $agent_nice =~ ^[0-9]+$ ]] && ((agent_nice <= 19)) || die_usage "--agent-nice must be 0..19"
[[ -z $wave || $wave =~ ^[1-9][0-9]*$ ]] || die_usage "--wave must be a positive integer"
[[ -z $start_timeout || $start_timeout =~ ^[1-9][0-9]*$ ]] || die_usage "--start-timeout must be a positive integer"
((EUID == 0)) || die_usage "needs root (ip netns)"
for c in ip jq python3 fast-discovery-server; do command -v "$c" > /dev/null || die_usage "$c is required"; done
for b in shoal-world shoal-agent shoal-observer; do
  [[ -x $SHOAL_BIN/$b ]] || die_usage "$SHOAL_BIN/$b not found (build first, or give --bin)"
done
n=$((hosts * per_host))
[[ -n $wave ]] || wave=$(((16 + hosts - 1) / hosts))
[[ -n $start_timeout ]] || start_timeout=$((60 + n / 4))
out=${out:-$SHOAL_RUNS/scaleout-$hosts-x-$per_host-$(date +%Y%m%d-%H%M%S)-$$}
mkdir -p "$out" || exit 1
out=$(cd "$out" && pwd)

tag=shso$$
subnet=10.$((RANDOM % 200 + 20)).$((RANDOM % 250)).
launchers=()   # launch-host.sh of each host, in its namespace
anchors=()     # one idle process per namespace: the sampler reads the namespace's counters there
sampler=""
cleanup() {
  local rc=$? pid
  [[ -n $sampler ]] && touch "$out/samples.stop"
  for pid in "${launchers[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for pid in "${launchers[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  shoal_stop_pids 1 "${launchers[@]}" "${anchors[@]}" ${sampler:+"$sampler"} 2>/dev/null
  shoal_netns_cleanup "$tag" || rc=1
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

shoal_alloc_domain domain || exit 1
# Fast DDS ends a process whose port would pass 65535 (PortParameters::getUnicastPort): the last
# participant id of a host (A - 1 on an agent host, 1 on the world's) must fit.
last_id=$((per_host > 1 ? per_host - 1 : 1))
((7400 + 250 * domain + 11 + 2 * last_id <= 65535)) \
  || fail "domain $domain has no port for participant id $last_id (7400 + 250 x domain + 11 + 2 x id > 65535): run again"

# --- the scenario: N robots, a big arena, exactly S steps
scenario=$out/scenario.yaml
# t_max = S / 10 as a decimal: the same double as S / 10.
scaled_scenario "$n" "$((steps / 10)).$((steps % 10))" "$scenario" --name "scaleout-$n" --end-after-escape 100000 \
  --no-obstacle --about "$n robots at random, one threat, $steps steps"
"$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error > "$out/robots" \
  || fail "the world refused the generated scenario $scenario"
(($(wc -l < "$out/robots") == n)) || fail "the scenario has $(wc -l < "$out/robots") robots, not $n"

# --- the network: h0 world + observer + server 0, h1..hH agents, ds1 the second server
shoal_netns_switch "$tag" || fail "cannot make the switch namespace"
host_names=(h0)
shoal_netns_host "$tag" h0 0 "${subnet}1" off || fail "cannot make host h0"
for ((i = 1; i <= hosts; i++)); do
  shoal_netns_host "$tag" "h$i" "$i" "${subnet}$((i + 1))" off || fail "cannot make host h$i"
  host_names+=("h$i")
done
server_list=${subnet}1:11811
if ((servers == 2)); then
  shoal_netns_host "$tag" ds1 $((hosts + 1)) "${subnet}$((hosts + 2))" off || fail "cannot make host ds1"
  host_names+=(ds1)
  server_list+=,${subnet}$((hosts + 2)):11811
fi
for h in "${host_names[@]}"; do
  ip netns exec "$tag-$h" sleep 100000 &
  anchors+=($!)
done
# shoal's QoS with a longer lease: on 2 cores 1000 processes starting up are not scheduled for
# seconds at a time, and a lease of 4 s lapses. A client repeats its announcement to the servers
# every clientAnnouncementPeriod until they answer (Fast DDS's default 450 ms): slower, so that
# a server that falls behind is not buried under repeats.
announce=$(((lease + 5) / 6))
sed -e "s|<leaseDuration><sec>[0-9]*</sec></leaseDuration>|<leaseDuration><sec>$lease</sec></leaseDuration>|" \
    -e "s|<leaseAnnouncement><sec>[0-9]*</sec></leaseAnnouncement>|<leaseAnnouncement><sec>$announce</sec></leaseAnnouncement><clientAnnouncementPeriod><sec>$client_period</sec></clientAnnouncementPeriod>|" \
    "$SHOAL_SOURCE/deploy/qos/shoal.xml" > "$out/qos-base.xml"
grep -q "<leaseDuration><sec>$lease</sec>" "$out/qos-base.xml" || fail "could not set the lease in $out/qos-base.xml"
"$here/hosts/make-profile.sh" server "$out/qos.xml" --server "$server_list" --base "$out/qos-base.xml" > /dev/null \
  || fail "make-profile.sh failed"
shoal_log "scaleout: $n agents on $hosts hosts (${subnet}2-$((hosts + 1))), world on ${subnet}1, servers $server_list; namespaces $tag-*"

sampler_hosts=()
for i in "${!host_names[@]}"; do sampler_hosts+=(--host "${host_names[$i]}=${anchors[$i]}"); done
python3 "$SHOAL_SOURCE/tools/bench/scaleout_sampler.py" "${sampler_hosts[@]}" --domain "$domain" \
  --out "$out/samples.jsonl" --stop "$out/samples.stop" --period 0.05 --pss-period 3 &
sampler=$!

# --- the run: every host's share through launch-host.sh, in its namespace
host_run() {  # NAME NICE ARGS...
  local name=$1 nice=$2
  shift 2
  ip netns exec "$tag-$name" nice -n "$nice" "$here/hosts/launch-host.sh" --bin "$SHOAL_BIN" --out "$out/$name" "$@" \
    > "$out/$name.log" 2>&1 &
  launchers+=($!)
}
common=(--domain "$domain" --qos "$out/qos.xml" --log-level info "${ids[@]}")
launch_epoch=$(date +%s.%N)
if ((servers == 2)); then
  host_run ds1 0 --roles server --server-address "${subnet}$((hosts + 2)):11811" --server-id 1
fi
host_run h0 0 --roles server,world,observer --server-address "${subnet}1:11811" --server-id 0 \
  --scenario "$scenario" --method "$method" --start-timeout "$start_timeout" --step-timeout 30 "${common[@]}"
world_launcher=${launchers[-1]}
for ((i = 1; i <= hosts; i++)); do
  host_run "h$i" "$agent_nice" --roles agents --agents "$(((i - 1) * per_host + 1))-$((i * per_host))" --method "$method" \
    --wave "$wave" --wave-pause "$wave_pause" --start-timeout "$start_timeout" "${common[@]}"
done

# The world ends the run; its host's launcher ends when the observer has the record. An observer
# the world never matched would wait for ever: 60 s after the world's report, it is stopped.
until [[ -f $out/h0/world.json ]] || ! shoal_alive "$world_launcher"; do sleep 0.5; done
for _ in $(seq 120); do shoal_alive "$world_launcher" || break; sleep 0.5; done
shoal_alive "$world_launcher" && { shoal_log "scaleout: host h0 still runs 60 s after the world's report: stopping it"; kill -TERM "$world_launcher"; }
rc=0
wait "$world_launcher" || rc=$?
((rc == 0)) || { tail -n 20 "$out/h0.log" >&2; fail "host h0 (world, observer) exited $rc (logs in $out/h0/logs)"; }
# The agents end on the world's end markers.
for ((i = 1; i <= hosts; i++)); do
  pid=${launchers[$((servers == 2 ? i + 1 : i))]}
  rc=0
  wait "$pid" || rc=$?
  ((rc == 0)) || { tail -n 20 "$out/h$i.log" >&2; fail "host h$i exited $rc (logs in $out/h$i/logs)"; }
done
touch "$out/samples.stop"
wait "$sampler"
sampler=""

# --- checks and figures
world=$out/h0/world.json
[[ -f $world ]] || fail "no world.json"
ln -sfn h0 "$out/run"
[[ $(jq -r .reason "$world") == t_max ]] || fail "the run ended by $(jq -r .reason "$world"), not t_max"
(($(jq .steps "$world") == steps)) || fail "the world ran $(jq .steps "$world") steps, not $steps"
[[ $(jq .lost_robots "$world") == "[]" ]] || fail "robots were lost: $(jq -c .lost_robots "$world")"
[[ $(jq .complete "$out/h0/summary.json") == true ]] || fail "the observer's record is incomplete"
rows=$(($(wc -l < "$out/h0/trajectories.csv") - 1))
((rows == n * steps)) || fail "trajectories.csv has $rows rows, not $n robots x $steps steps"
for ((i = 1; i <= hosts; i++)); do
  for ((id = (i - 1) * per_host + 1; id <= i * per_host; id++)); do
    grep -q "agent $id done after $steps views" "$out/h$i/logs/agent-$id.log" 2> /dev/null ||
      fail "agent $id (host h$i) did not answer all $steps views: $(tail -n 1 "$out/h$i/logs/agent-$id.log" 2>&1)"
  done
done
shoal_log "scaleout: run complete: $steps steps, $n agents answered every view, $rows trajectory rows"
report_hosts=(--host h0=0)
for ((i = 1; i <= hosts; i++)); do report_hosts+=(--host "h$i=$per_host"); done
((servers == 2)) && report_hosts+=(--host ds1=0)
setup=$(jq -nc --argjson h "$hosts" --argjson a "$per_host" --argjson s "$servers" --argjson w "$wave" \
  --arg p "$wave_pause" --arg m "$method" --arg c "$(git -C "$SHOAL_SOURCE" rev-parse --short HEAD 2> /dev/null || echo unknown)" \
  '{agent_hosts: $h, agents_per_host: $a, agents: ($h * $a), servers: $s, wave: $w, wave_pause_s: ($p | tonumber),
    method: $m, commit: $c, lease_s: '"$lease"', agent_nice: '"$agent_nice"', client_announcement_period_s: '"$client_period"', transport: "UDPv4, multicast off, Discovery Server clients"}')
python3 "$SHOAL_SOURCE/tools/bench/scaleout_report.py" --samples "$out/samples.jsonl" --world "$world" \
  --launch-epoch "$launch_epoch" "${report_hosts[@]}" --setup "$setup" --json "$out/scaleout.json" \
  || fail "scaleout_report.py failed"
echo "scaleout: $out/scaleout.json"
exit 0
