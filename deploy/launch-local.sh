#!/usr/bin/env bash
# Runs one distributed shoal run on this host: the world, the observer and one
# agent process per robot of the scenario, each logging to its own file in
# the run directory. Ctrl-C ends the run cleanly; no process is left behind.
#
#   deploy/launch-local.sh SCENARIO [--out DIR] [--method M] [--params F]
#       [--realtime [--rate X]] [--domain D] [--debug] [--record-views]
#       [--qos FILE] [--transport T] [--secure DIR] [--start-timeout S] [--step-timeout S]
#       [--omit-agent ID]... [--bin DIR] [--log-level L]
#       [--discovery-server | --no-discovery-server] [--wave N] [--wave-pause S]
#
# Above 48 agents (or with --discovery-server) it starts a Fast DDS Discovery
# Server (fast-discovery-server, what `fastdds discovery` runs) on 127.0.0.1,
# port 7000 + domain, points every process at it through a profile written by
# deploy/hosts/make-profile.sh (server mode: UDPv4 only), and gives every
# process an explicit --participant-id (observer 0, world 1, agents 2..), as
# automatic ids stop near 100 participants per host. Agents start in waves of
# --wave (default 32, 4 with --secure) with --wave-pause seconds (default 1) between waves.
# --secure without --start-timeout: the world waits 30 s + 3 s per robot.
# --transport udp: measured faster than Fast DDS's default SHM + UDP (bench.sh).
#
# It ends by printing the run's summary on stdout (success, escape time,
# energy, collisions, lost members, ...: the lines shoal-sim prints).
#
# Exit code: 0 when every process exited 0, 130 when interrupted, 2 on bad
# arguments, 1 otherwise.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/lib/processes.sh"

usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die_usage() { echo "launch-local: $*" >&2; usage >&2; exit 2; }

scenario="" out="" method="shoal" params="" realtime=0 rate="" domain="" debug=0 record_views=0
qos="" transport="" secure="" start_timeout="" step_timeout="" log_level="info" omit=()
discovery_server=auto wave="" wave_pause=1
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --out) out=${2:?--out needs a directory}; shift ;;
    --method) method=${2:?--method needs a name}; shift ;;
    --params) params=${2:?--params needs a file}; shift ;;
    --realtime) realtime=1 ;;
    --rate) rate=${2:?--rate needs a number}; shift ;;
    --domain) domain=${2:?--domain needs an id}; shift ;;
    --debug) debug=1 ;;
    --record-views) record_views=1 ;;
    --qos) qos=${2:?--qos needs a file}; shift ;;
    --transport) transport=${2:?--transport needs a name}; shift ;;
    --secure) secure=${2:?--secure needs a credentials directory}; shift ;;
    --start-timeout) start_timeout=${2:?}; shift ;;
    --step-timeout) step_timeout=${2:?}; shift ;;
    --omit-agent) omit+=("${2:?--omit-agent needs an id}"); shift ;;
    --bin) SHOAL_BIN=${2:?--bin needs a directory}; shift ;;
    --log-level) log_level=${2:?}; shift ;;
    --discovery-server) discovery_server=1 ;;
    --no-discovery-server) discovery_server=0 ;;
    --wave) wave=${2:?--wave needs a number}; shift ;;
    --wave-pause) wave_pause=${2:?--wave-pause needs seconds}; shift ;;
    -*) die_usage "unknown option $1" ;;
    *) [[ -z $scenario ]] || die_usage "more than one scenario given"; scenario=$1 ;;
  esac
  shift
done
[[ -n $scenario ]] || die_usage "no scenario given"
[[ -f $scenario ]] || die_usage "scenario $scenario does not exist"
[[ -z $params || -f $params ]] || die_usage "params file $params does not exist"
[[ -z $rate || $realtime == 1 ]] || die_usage "--rate needs --realtime"
[[ -z $secure || -d $secure ]] || die_usage "credentials directory $secure does not exist"
[[ -z $wave || $wave =~ ^[1-9][0-9]*$ ]] || die_usage "--wave must be a positive integer"
[[ $wave_pause =~ ^[0-9]+([.][0-9]+)?$ ]] || die_usage "--wave-pause must be a number of seconds"
for b in shoal-world shoal-agent shoal-observer; do
  [[ -x $SHOAL_BIN/$b ]] || die_usage "$SHOAL_BIN/$b not found (build first, or give --bin)"
done

ids=$("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error) \
  || die_usage "the world refused the scenario $scenario"
[[ -n $ids ]] || die_usage "scenario $scenario has no robots"
# Secure start-up: every pair of participants runs a handshake, and on a loaded
# machine they pile up (at load 20-40, 1 of 5 secure starts of 13 agents timed
# out after 30 s, agents re-joining again and again). Unless told otherwise, a
# secure launch starts agents in waves of 4 and gives the world 30 s + 3 s per
# robot to see them all.
n_robots=$(wc -w <<< "$ids")
if [[ -z $wave ]]; then
  wave=32
  [[ -n $secure ]] && wave=4
fi
if [[ -n $secure && -z $start_timeout ]]; then
  start_timeout=$((30 + 3 * n_robots))
fi
# Pre-flight: the parameters are checked too before anything is started or
# written (the world's check above prints the scenario's file:line: field: reason).
params_args=()
[[ -n $params ]] && params_args=(--params "$params")
effective_params=$("$SHOAL_BIN/shoal-agent" "${params_args[@]}" --print-params-canonical --log-level error) \
  || die_usage "the agents refused the parameters ${params:-(defaults)}"

if [[ -z $domain ]]; then
  shoal_alloc_domain domain || exit 1
fi
if [[ -z $out ]]; then
  name=$(basename "$scenario" .yaml)
  out="$SHOAL_RUNS/$name-$(date +%Y%m%d-%H%M%S)-$$"
fi
mkdir -p "$out/logs" || exit 1
: > "$out/logs/pids"
echo "launch $(date +%s.%N)" > "$out/logs/times"  # deploy/bench.sh: start-up time

# The Discovery Server, above 48 agents or when asked. Not one of the run's
# processes (it never ends by itself): stopped after the others, and named
# shoal-discovery-server so a pid-file clean-up finds it.
if [[ $discovery_server == auto ]]; then
  discovery_server=0
  (($(wc -w <<< "$ids") > 48)) && discovery_server=1
fi
ds_pid="" explicit_ids=0 next_id=0 pid_args=()
if ((discovery_server)); then
  command -v fast-discovery-server > /dev/null || die_usage "fast-discovery-server not found (apt install fastdds-tools)"
  ds_port=$((7000 + domain))  # below 7400: never an RTPS port of any domain
  "$here/hosts/make-profile.sh" server "$out/qos-discovery-server.xml" --server "127.0.0.1:$ds_port" \
    ${qos:+--base "$qos"} > /dev/null || exit 1
  qos=$out/qos-discovery-server.xml
  (exec -a shoal-discovery-server fast-discovery-server -i 0 -l 127.0.0.1 -p "$ds_port") \
    > "$out/logs/discovery-server.log" 2>&1 &
  ds_pid=$!
  shoal_track "$ds_pid"
  echo "$ds_pid shoal-discovery-server" >> "$out/logs/pids"
  explicit_ids=1
  shoal_log "Fast DDS Discovery Server on 127.0.0.1:$ds_port (pid $ds_pid), explicit participant ids"
fi
# Sets pid_args to the next process's --participant-id (when ids are explicit).
next_participant() {
  pid_args=()
  ((explicit_ids)) || return 0
  pid_args=(--participant-id "$next_id")
  next_id=$((next_id + 1))
}

# The effective parameters, exactly as the agents use them (canonical YAML,
# the text whose SHA-256 is the summary's params_sha256).
agent_common=(--domain "$domain" --log-level "$log_level")
[[ -n $qos ]] && agent_common+=(--qos "$qos")
# --transport udp is faster than Fast DDS's default SHM + UDP in lock-step (measured by
# deploy/bench.sh); the default stays SHM + UDP, which tests/integration/security/shm_plaintext.sh needs.
[[ -n $transport ]] && agent_common+=(--transport "$transport")
# --secure: each process gets a private directory (under a fresh 0700 directory,
# removed at exit) with only the CA certificates, CRL, governance and its own
# key, certificate and permissions (bundle-for-host.sh), never the CA keys or
# another process's key.
creds_root=""
secure_for() {  # IDENTITY: sets secure_args
  secure_args=()
  [[ -n $secure ]] || return 0
  "$here/security/bundle-for-host.sh" "$secure" "$creds_root/$1" "$1" > /dev/null || exit 2
  secure_args=(--secure "$creds_root/$1")
}
printf '%s\n' "$effective_params" > "$out/params.yaml"

declare -A name_of=()  # pid -> process name
declare -A rc_of=()    # process name -> exit code
start_proc() {  # NAME LOGFILE CMD...
  local name=$1 log=$2
  shift 2
  "$@" > "$log" 2>&1 &
  name_of[$!]=$name
  shoal_track $!
  echo "$! $name" >> "$out/logs/pids"  # lets a test clean up even if this script is killed
}

interrupted=0
world_pid=""
# The escalation ladder for processes that do not end by themselves. The
# timer is a child like the others, so `wait -n` notices when it fires.
timer_pid="" next_step=""
arm() {  # SECONDS STEP
  [[ -n $timer_pid ]] && kill "$timer_pid" 2>/dev/null
  sleep "$1" & timer_pid=$!
  next_step=$2
}
signal_all() { local pid; for pid in "${!name_of[@]}"; do kill "-$1" "$pid" 2>/dev/null; done; }
escalate() {
  case $next_step in
    int) shoal_log "still running: ${name_of[*]}: SIGINT"; signal_all INT; arm 10 term ;;
    term) shoal_log "still running: ${name_of[*]}: SIGTERM"; signal_all TERM; arm 5 kill ;;
    kill) shoal_log "still running: ${name_of[*]}: SIGKILL"; signal_all KILL; timer_pid="" ;;
  esac
}
# Ctrl-C: the world ends the run and sends its end markers, so the others
# stop on their own; whoever is still there after 3 s gets SIGINT too.
# SIGTERM (a supervisor stopping us): every process is told at once.
forward_interrupt() {
  local sig=$1
  ((interrupted)) && return
  interrupted=1
  shoal_log "SIG$sig: ending the run"
  if [[ $sig == TERM ]]; then
    signal_all TERM
    arm 5 kill
  elif [[ -n $world_pid && -n ${name_of[$world_pid]:-} ]]; then
    kill -INT "$world_pid" 2>/dev/null
    arm 3 int
  else
    signal_all INT
    arm 10 term
  fi
}
trap 'forward_interrupt INT' INT
trap 'forward_interrupt TERM' TERM
launch_on_exit() {
  local rc=$?
  shoal_stop_tracked 5
  [[ -n $creds_root ]] && rm -rf "$creds_root"
  exit $rc
}
trap launch_on_exit EXIT
if [[ -n $secure ]]; then
  creds_root=$(mktemp -d "${TMPDIR:-/tmp}/shoal-credentials.XXXXXX") || exit 1
fi

shoal_log "run directory $out, DDS domain $domain, $(wc -w <<< "$ids") robots"
shoal_log "programs in $SHOAL_BIN"
next_participant
secure_for observer
start_proc observer "$out/logs/observer.log" "$SHOAL_BIN/shoal-observer" --out "$out" "${agent_common[@]}" \
  "${secure_args[@]}" "${pid_args[@]}"
next_participant
world_pid_args=("${pid_args[@]}")
started_agents=0
for id in $ids; do
  [[ " ${omit[*]} " == *" $id "* ]] && { shoal_log "not starting agent $id (--omit-agent)"; continue; }
  # Waves: hundreds of participants announcing themselves at once stall discovery.
  if ((started_agents > 0 && started_agents % wave == 0)); then
    shoal_log "$started_agents agents started; next wave in $wave_pause s"
    sleep "$wave_pause"
  fi
  started_agents=$((started_agents + 1))
  next_participant
  extra=()
  ((debug)) && extra+=(--debug)
  if ((record_views)); then
    mkdir -p "$out/views"
    extra+=(--record-views "$out/views/agent-$id.csv")
  fi
  secure_for "agent_$id"
  start_proc "agent-$id" "$out/logs/agent-$id.log" \
    "$SHOAL_BIN/shoal-agent" --id "$id" --method "$method" "${params_args[@]}" "${extra[@]}" "${agent_common[@]}" \
    "${secure_args[@]}" "${pid_args[@]}"
done
secure_for world
world_args=(--scenario "$scenario" --out "$out" "${agent_common[@]}" "${secure_args[@]}" "${world_pid_args[@]}")
if ((realtime)); then
  world_args+=(--realtime)
  [[ -n $rate ]] && world_args+=(--rate "$rate")
fi
[[ -n $start_timeout ]] && world_args+=(--start-timeout "$start_timeout")
[[ -n $step_timeout ]] && world_args+=(--step-timeout "$step_timeout")
echo "world $(date +%s.%N)" >> "$out/logs/times"
start_proc world "$out/logs/world.log" "$SHOAL_BIN/shoal-world" "${world_args[@]}"
world_pid=$!
began=$SECONDS

# Reap children as they end. Once the world is done the others have 30 s to
# follow it, then the escalation ladder starts.
while ((${#name_of[@]})); do
  done_pid=""
  wait -n -p done_pid
  rc=$?
  [[ -n ${done_pid:-} ]] || continue  # a trapped signal interrupted wait
  if [[ $done_pid == "$timer_pid" ]]; then
    timer_pid=""
    escalate
    continue
  fi
  [[ -n ${name_of[$done_pid]:-} ]] || continue
  name=${name_of[$done_pid]}
  unset "name_of[$done_pid]"
  rc_of[$name]=$rc
  ((rc == 0)) || shoal_log "$name exited with $rc (log: $out/logs/$name.log)"
  [[ $done_pid == "$world_pid" && -z $timer_pid ]] && ((${#name_of[@]})) && arm 30 term
done
[[ -n $timer_pid ]] && { kill "$timer_pid" 2>/dev/null; wait "$timer_pid" 2>/dev/null; }
[[ -n $ds_pid ]] && shoal_stop_pids 5 "$ds_pid"
trap - INT TERM

failed=()
for name in "${!rc_of[@]}"; do ((rc_of[$name] == 0)) || failed+=("$name=${rc_of[$name]}"); done
shoal_log "run took $((SECONDS - began)) s; run directory $out"
# The run's summary on stdout, the lines shoal-sim prints at its end (one
# formatter, in the observer: summary.json read back).
if [[ -f $out/summary.json ]]; then
  "$SHOAL_BIN/shoal-observer" --out "$out" --print-summary || shoal_log "no summary: $out/summary.json is unreadable"
fi
if ((interrupted)); then
  exit 130
fi
if ((${#failed[@]})); then
  shoal_log "failed: ${failed[*]}"
  exit 1
fi
exit 0
