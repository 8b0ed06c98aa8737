#!/usr/bin/env bash
# Runs the shoal processes one host contributes to a run that spans several hosts: any of the world,
# the observer, a set of agents, and the Fast DDS discovery server. Start it on every host (any
# order; the world waits for all agents up to --start-timeout). Each process logs to
# OUT/logs/<name>.log; Ctrl-C or SIGTERM stops them all; no process is left behind.
#
#   deploy/hosts/launch-host.sh --roles ROLES [--scenario F] [--agents IDS] [--out DIR]
#       [--domain D] [--qos FILE] [--secure DIR] [--server-address IP[:PORT]]
#       [--method M] [--params F] [--realtime [--rate X]] [--start-timeout S]
#       [--step-timeout S] [--transport T] [--mcap] [--bin DIR] [--log-level L] [--server-id I]
#       [--participant-ids FIRST] [--wave N [--wave-pause S]] [--world-grace S] [--anonymous-names]
#   deploy/hosts/launch-host.sh --manifest F --host NAME [--out DIR] [--scenario F] [--method M]
#       [--params F] [--realtime [--rate X]] [--start-timeout S] [--step-timeout S] [--bin DIR]
#       [--log-level L] [--participant-ids FIRST] [--wave N [--wave-pause S]] [--world-grace S]
#       [--anonymous-names] [--mcap]
#
#   ROLES    comma list of world, observer, agents, server
#   IDS      agent ids run here: 1-7 | 1,3,5 | 8-13,20 | all (all robots of --scenario)
#   --qos    the profile from deploy/hosts/make-profile.sh; the same file on every host
#   --secure credentials directory holding this host's identities (deploy/security/)
#   --server-address  server role: where fast-discovery-server listens (default port 11811)
#   --world-grace  seconds the observer and agents wait for a world they heard and then cannot
#               hear (a cut link outlasting the 4 s DDS lease), counted from the lease running out,
#               before giving up (exit 1; the record ends world_lost); default: they give up at
#               once. Not for a world never heard (agents give up on --start-timeout)
#   --anonymous-names  every process announces a random participant name (--participant-name
#               anonymous), not its role (docs/security-hardening.md: what this hides and not)
#   --server-id I     server role: the server's id (`fast-discovery-server -i I`, default 0); a
#                     second, redundant server is id 1 (make-profile.sh --server A,B)
#   --participant-ids FIRST  explicit Fast DDS participant ids on this host, from FIRST: observer,
#               world, then the agents in order. Needed beyond about 100 participants on a host:
#               automatic ids probe at most 100 ports past the first (docs/scaleout.md)
#   --wave N    start agents N at a time, --wave-pause S seconds (default 1) apart (default: all)
#   --start-timeout S  how long the world waits for every agent, and an agent for its first view
#   --manifest  swarm manifest (docs/install.md): it gives this host's roles, agents, domain,
#               security bundle, and the discovery profile (written to OUT/qos-manifest.xml);
#               shoal-manifest checks it first (file:line: field: reason, exit 2)
#   --mcap   observer role: also write run.mcap into the run directory (docs/ros2.md)
#
# The host with the observer ends by printing the run's summary on stdout (as launch-local.sh).
# Exit code: 0 when every process exited 0, 130 when interrupted, 2 on bad arguments, 1 otherwise.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../lib/processes.sh"

usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die_usage() { echo "launch-host: $*" >&2; exit 2; }

roles="" scenario="" agent_spec="" out="" domain="" qos="" secure="" server_address="" method="shoal"
params="" realtime=0 rate="" start_timeout="" step_timeout="" transport="" log_level="info"
manifest="" host_name="" mcap=0 world_grace="" anonymous_names=0
server_id=0 first_participant_id="" wave="" wave_pause=1
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --roles) roles=${2:?--roles needs a list}; shift ;;
    --scenario) scenario=${2:?--scenario needs a file}; shift ;;
    --agents) agent_spec=${2:?--agents needs ids}; shift ;;
    --out) out=${2:?--out needs a directory}; shift ;;
    --domain) domain=${2:?--domain needs an id}; shift ;;
    --qos) qos=${2:?--qos needs a file}; shift ;;
    --secure) secure=${2:?--secure needs a directory}; shift ;;
    --server-address) server_address=${2:?--server-address needs IP[:PORT]}; shift ;;
    --method) method=${2:?}; shift ;;
    --params) params=${2:?}; shift ;;
    --realtime) realtime=1 ;;
    --rate) rate=${2:?}; shift ;;
    --start-timeout) start_timeout=${2:?}; shift ;;
    --step-timeout) step_timeout=${2:?}; shift ;;
    --transport) transport=${2:?}; shift ;;
    --bin) SHOAL_BIN=${2:?}; shift ;;
    --log-level) log_level=${2:?}; shift ;;
    --mcap) mcap=1 ;;
    --manifest) manifest=${2:?--manifest needs a file}; shift ;;
    --world-grace) world_grace=${2:?--world-grace needs seconds}; shift ;;
    --anonymous-names) anonymous_names=1 ;;
    --host) host_name=${2:?--host needs a name}; shift ;;
    --server-id) server_id=${2:?--server-id needs a number}; shift ;;
    --participant-ids) first_participant_id=${2:?--participant-ids needs the first id}; shift ;;
    --wave) wave=${2:?--wave needs a number}; shift ;;
    --wave-pause) wave_pause=${2:?--wave-pause needs seconds}; shift ;;
    *) die_usage "unknown argument $1 (see --help)" ;;
  esac
  shift
done

# A manifest gives what the options would: this host's share of the swarm.
manifest_mode=""
if [[ -n $manifest ]]; then
  [[ -n $host_name ]] || die_usage "--manifest needs --host NAME"
  [[ -z $roles$agent_spec$domain$qos$secure$server_address ]] \
    || die_usage "--manifest gives roles, agents, domain, QoS and security: not --roles, --agents, --domain, --qos, --secure or --server-address too"
  [[ -x $SHOAL_BIN/shoal-manifest ]] || die_usage "$SHOAL_BIN/shoal-manifest not found (build first, or give --bin)"
  share=$("$SHOAL_BIN/shoal-manifest" host "$manifest" "$host_name" ${scenario:+--scenario "$scenario"}) || exit 2
  declare -A m=()
  while IFS='=' read -r key value; do m[$key]=$value; done <<<"$share"
  roles=${m[roles]} agent_spec=${m[agents]} domain=${m[domain]} secure=${m[security]}
  server_address=${m[server_address]} manifest_mode=${m[discovery]}
  [[ -n $scenario ]] || scenario=${m[scenario]}
elif [[ -n $host_name ]]; then
  die_usage "--host needs --manifest"
fi

declare -A want=()
IFS=, read -r -a role_list <<<"$roles"
for r in "${role_list[@]}"; do
  case $r in world|observer|agents|server) want[$r]=1 ;; *) die_usage "unknown role '$r' (world, observer, agents, server)" ;; esac
done
((${#want[@]})) || die_usage "no --roles given"
dds_roles=$(( ${want[world]:-0} + ${want[observer]:-0} + ${want[agents]:-0} ))
if ((dds_roles)); then
  [[ -n $domain ]] || die_usage "--domain is required (the same on every host)"
  [[ $domain =~ ^[0-9]+$ ]] && ((domain <= 232)) || die_usage "--domain must be 0..232"
  for b in shoal-world shoal-agent shoal-observer; do
    [[ -x $SHOAL_BIN/$b ]] || die_usage "$SHOAL_BIN/$b not found (build first, or give --bin)"
  done
fi
[[ -z $qos || -f $qos ]] || die_usage "QoS profile $qos does not exist"
[[ -z $secure || -d $secure ]] || die_usage "credentials directory $secure does not exist"
[[ -z $params || -f $params ]] || die_usage "params file $params does not exist"
[[ -z $rate || $realtime == 1 ]] || die_usage "--rate needs --realtime"
[[ $server_id =~ ^[0-9]+$ ]] && ((server_id < 256)) || die_usage "--server-id must be 0..255"
[[ -z $first_participant_id || $first_participant_id =~ ^[0-9]+$ ]] || die_usage "--participant-ids must be a number"
[[ -z $wave || $wave =~ ^[1-9][0-9]*$ ]] || die_usage "--wave must be a positive integer"
[[ $wave_pause =~ ^[0-9]+([.][0-9]+)?$ ]] || die_usage "--wave-pause must be a number of seconds"
# Checked here, not only by the programs: they would exit 2 one by one, after the others started.
[[ -z $world_grace || $world_grace =~ ^[0-9]+([.][0-9]+)?$ ]] || die_usage "--world-grace must be a number of seconds"
if [[ -n ${want[world]:-} || $agent_spec == all ]]; then
  [[ -n $scenario && -f $scenario ]] || die_usage "the world and --agents all need --scenario FILE"
fi
if [[ -n ${want[server]:-} ]]; then
  [[ -n $server_address ]] || die_usage "the server role needs --server-address IP[:PORT]"
  command -v fast-discovery-server >/dev/null || die_usage "fast-discovery-server not found (Debian package fastdds-tools)"
fi
[[ -n $out ]] || out="$SHOAL_RUNS/host-$(hostname)-$(date +%Y%m%d-%H%M%S)-$$"
mkdir -p "$out/logs" || exit 1
if [[ -n $manifest_mode ]]; then
  profile_args=()
  case $manifest_mode in
    server) profile_args=(--server "$server_address") ;;
    peers)  # make-profile.sh reaches 64 participants per host unless told more
      profile_args=(--peers "${m[peers]}")
      ((m[max_per_host] > 64)) && profile_args+=(--max-per-host "${m[max_per_host]}") ;;
  esac
  "$here/make-profile.sh" "$manifest_mode" "$out/qos-manifest.xml" "${profile_args[@]}" > /dev/null || exit 1
  qos=$out/qos-manifest.xml
fi
[[ -n $qos ]] && qos=$(cd "$(dirname "$qos")" && pwd)/$(basename "$qos")
[[ -n $secure ]] && secure=$(cd "$secure" && pwd)

# Agent ids: ranges and lists, or every robot of the scenario.
agent_ids=()
if [[ -n ${want[agents]:-} ]]; then
  [[ -n $agent_spec ]] || die_usage "the agents role needs --agents IDS"
  if [[ $agent_spec == all ]]; then
    mapfile -t agent_ids < <("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error)
  else
    IFS=, read -r -a parts <<<"$agent_spec"
    for p in "${parts[@]}"; do
      if [[ $p =~ ^([0-9]+)-([0-9]+)$ ]] && ((BASH_REMATCH[1] <= BASH_REMATCH[2])); then
        for ((i = BASH_REMATCH[1]; i <= BASH_REMATCH[2]; i++)); do agent_ids+=("$i"); done
      elif [[ $p =~ ^[0-9]+$ ]]; then
        agent_ids+=("$p")
      else
        die_usage "--agents: '$p' is neither an id nor a range a-b"
      fi
    done
  fi
  ((${#agent_ids[@]})) || die_usage "--agents selects no agent"
fi

common=(--domain "$domain" --log-level "$log_level")
[[ -n $qos ]] && common+=(--qos "$qos")
[[ -n $transport ]] && common+=(--transport "$transport")
[[ -n $secure ]] && common+=(--secure "$secure")
((anonymous_names)) && common+=(--participant-name anonymous)
grace=()
[[ -n $world_grace ]] && grace=(--world-grace "$world_grace")

declare -A name_of=()  # pid -> process name
declare -A rc_of=()    # process name -> exit code
server_pid=""
start_proc() {  # NAME CMD...
  local name=$1
  shift
  "$@" >"$out/logs/$name.log" 2>&1 &
  name_of[$!]=$name
  shoal_track $!
}

interrupted=0
forward() {
  ((interrupted)) && return
  interrupted=1
  shoal_log "launch-host: interrupt: stopping ${name_of[*]}"
  local pid
  for pid in "${!name_of[@]}"; do kill -INT "$pid" 2>/dev/null; done
}
trap forward INT TERM
trap shoal_on_exit EXIT

if [[ -n ${want[server]:-} ]]; then
  ip=${server_address%%:*} port=11811
  [[ $server_address == *:* ]] && port=${server_address##*:}
  # UDPv4 with 4 MiB socket buffers, as shoal's own participants: with the default buffer
  # (net.core.rmem_default, 208 KiB) the server's socket overflowed when 256 clients on 8 hosts
  # announced themselves (35 000 datagrams dropped), and the world never matched them.
  cat > "$out/discovery-server.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8" ?>
<!-- Written by deploy/hosts/launch-host.sh: the discovery server's participant. Its id, address
     and port come from fast-discovery-server's -i, -l and -p. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>shoal_server_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="shoal_discovery_server" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>shoal_server_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
        <builtin>
          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
XML
  start_proc discovery-server fast-discovery-server -i "$server_id" -l "$ip" -p "$port" -x "$out/discovery-server.xml"
  server_pid=$!
  shoal_log "discovery server $server_id on $ip:$port (pid $server_pid)"
fi
# Sets pid_args to the next process's --participant-id (when ids are explicit).
next_id=${first_participant_id:-0} pid_args=()
next_participant() {
  pid_args=()
  [[ -n $first_participant_id ]] || return 0
  pid_args=(--participant-id "$next_id")
  next_id=$((next_id + 1))
}
if [[ -n ${want[observer]:-} ]]; then
  observer_args=()
  if ((mcap)); then observer_args+=(--mcap); fi
  next_participant
  start_proc observer "$SHOAL_BIN/shoal-observer" --out "$out" "${common[@]}" "${grace[@]}" "${pid_args[@]}" \
    "${observer_args[@]}"
fi
world_pid_args=()
[[ -n ${want[world]:-} ]] && { next_participant; world_pid_args=("${pid_args[@]}"); }
params_args=()
[[ -n $params ]] && params_args=(--params "$params")
# --start-timeout is also how long an agent waits for its first view (its default: 120 s).
[[ -n $start_timeout ]] && params_args+=(--start-timeout "$start_timeout")
started=0
for id in "${agent_ids[@]}"; do
  # Waves: hundreds of participants announcing themselves at once stall discovery.
  if [[ -n $wave ]] && ((started > 0 && started % wave == 0)); then sleep "$wave_pause"; fi
  started=$((started + 1))
  next_participant
  start_proc "agent-$id" "$SHOAL_BIN/shoal-agent" --id "$id" --method "$method" "${params_args[@]}" "${common[@]}" \
    "${grace[@]}" "${pid_args[@]}"
done
if [[ -n ${want[world]:-} ]]; then
  world_args=(--scenario "$scenario" --out "$out" "${common[@]}" "${world_pid_args[@]}")
  if ((realtime)); then
    world_args+=(--realtime)
    [[ -n $rate ]] && world_args+=(--rate "$rate")
  fi
  [[ -n $start_timeout ]] && world_args+=(--start-timeout "$start_timeout")
  [[ -n $step_timeout ]] && world_args+=(--step-timeout "$step_timeout")
  start_proc world "$SHOAL_BIN/shoal-world" "${world_args[@]}"
fi
shoal_log "host ${host_name:-$(hostname)}: roles $roles${agent_ids:+, agents ${agent_ids[*]}}; domain $domain; logs in $out/logs"

# Reap children as they end; the discovery server (if any) is stopped once the others are done.
began=$SECONDS
while ((${#name_of[@]})); do
  if [[ -n $server_pid && ${#name_of[@]} == 1 && -n ${name_of[$server_pid]:-} ]] && ((dds_roles)); then
    kill -TERM "$server_pid" 2>/dev/null
    wait "$server_pid" 2>/dev/null
    unset "name_of[$server_pid]"
    rc_of[discovery-server]=0
    break
  fi
  done_pid=""
  wait -n -p done_pid
  rc=$?
  [[ -n ${done_pid:-} && -n ${name_of[$done_pid]:-} ]] || continue
  name=${name_of[$done_pid]}
  unset "name_of[$done_pid]"
  rc_of[$name]=$rc
  ((rc == 0)) || shoal_log "$name exited with $rc (log: $out/logs/$name.log)"
done
trap - INT TERM

failed=()
for name in "${!rc_of[@]}"; do ((rc_of[$name] == 0)) || failed+=("$name=${rc_of[$name]}"); done
shoal_log "host $(hostname) done after $((SECONDS - began)) s"
# The observer's host ends with the run's summary on stdout, as launch-local.sh.
if [[ -n ${want[observer]:-} && -f $out/summary.json ]]; then
  "$SHOAL_BIN/shoal-observer" --out "$out" --print-summary || shoal_log "no summary: $out/summary.json is unreadable"
fi
((interrupted)) && exit 130
if ((${#failed[@]})); then
  shoal_log "failed: ${failed[*]}"
  exit 1
fi
exit 0
