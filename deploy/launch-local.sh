#!/usr/bin/env bash
# Runs one distributed shoal run on this host: the world, the observer and one
# agent process per robot of the scenario, each logging to its own file in
# the run directory. Ctrl-C ends the run cleanly; no process is left behind.
#
#   deploy/launch-local.sh SCENARIO [--out DIR] [--method M] [--params F]
#       [--realtime [--rate X]] [--domain D] [--debug] [--record-views] [--mcap]
#       [--qos FILE] [--transport T] [--secure DIR] [--start-timeout S] [--step-timeout S]
#       [--omit-agent ID]... [--bin DIR] [--log-level L]
#       [--discovery-server | --no-discovery-server] [--wave N] [--wave-pause S] [--users]
#       [--restart-crashed K]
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
# --mcap: the observer also writes run.mcap into the run directory (docs/ros2.md).
#
# --secure: the world re-reads the CRL while the run goes on. The launcher copies
# DIR/identity_ca.crl.pem into every process's bundle within 0.5 s of a change
# (make-credentials.sh --revoke), and the world then refuses the revoked robot's
# commands for good (world.json "revocations"; docs/security-hardening.md).
#
# --users (root only): every process runs as its own system user (shoal-world,
# shoal-observer, shoal-agent-<id>; made with useradd when missing), owning its
# credentials bundle (0700) alone, so one compromised agent cannot read another's
# key. It implies --transport udp unless --transport is given: Fast DDS's shared
# memory segments are made 0644 by their owner, so processes of different users
# cannot hand each other samples through them.
#
# A process that dies of SIGSEGV, SIGABRT (or another core-dumping signal)
# leaves logs/<name>.backtrace.txt (gdb on its core: every process runs with
# cores enabled in logs/cores/<name>/, removed unless SHOAL_KEEP_CORES=1); one
# that must be killed because it does not end leaves logs/<name>.hang.txt.
#
# --restart-crashed K: an agent that crashes (a core-dumping signal) while the
# world runs is started again 5 s later (the dead participant's lease), up to
# K times per agent (default 0: a crash fails the run). Its new participant claims the robot back (a rejoin in
# world.json); the crash stays in the log and its backtrace is kept. Without
# --transport it comes back over UDP only: Fast DDS 2.9.1's shared memory does
# not survive a crashed process (docs/faults.md).
#
# It ends by printing the run's summary on stdout (success, escape time,
# energy, collisions, lost members, ...: the lines shoal-sim prints).
#
# Exit code: 0 when every process exited 0, 130 when interrupted, 2 on bad
# arguments, 1 otherwise.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/lib/processes.sh"
source "$here/lib/crash_capture.sh"

usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die_usage() { echo "launch-local: $*" >&2; usage >&2; exit 2; }

scenario="" out="" method="shoal" params="" realtime=0 rate="" domain="" debug=0 record_views=0 mcap=0
qos="" transport="" secure="" start_timeout="" step_timeout="" log_level="info" omit=()
discovery_server=auto wave="" wave_pause=1 users=0 restart_crashed=0
readonly restart_delay=5  # s: the participant lease (4 s) and a margin
readonly run_group=shoal-run  # --users: the group of the world and the observer, who write the run directory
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
    --mcap) mcap=1 ;;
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
    --users) users=1 ;;
    --restart-crashed) restart_crashed=${2:?--restart-crashed needs a count}; shift ;;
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
[[ $restart_crashed =~ ^[0-9]+$ ]] || die_usage "--restart-crashed must be a count"
for b in shoal-world shoal-agent shoal-observer; do
  [[ -x $SHOAL_BIN/$b ]] || die_usage "$SHOAL_BIN/$b not found (build first, or give --bin)"
done
if ((users)); then
  ((EUID == 0)) || die_usage "--users needs root: it makes system users and starts each process as its own"
  for b in setpriv useradd groupadd; do
    command -v "$b" > /dev/null || die_usage "--users needs $b (util-linux, passwd)"
  done
  [[ -n $transport ]] || transport=udp
fi

# Absolute: every process runs in a core directory of its own (crash_capture.sh).
scenario=$(realpath "$scenario") SHOAL_BIN=$(realpath "$SHOAL_BIN")
[[ -n $params ]] && params=$(realpath "$params")
[[ -n $qos ]] && qos=$(realpath -m "$qos")
[[ -n $secure ]] && secure=$(realpath "$secure")
[[ -n $out ]] && out=$(realpath -m "$out")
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

# --users: as_user NAME [GROUP] makes the system user when missing and sets
# run_as to the prefix that starts a program as it (setpriv execs: the pid
# the launcher tracks is the program's own).
run_as=()
as_user() {
  run_as=()
  ((users)) || return 0
  local user=$1 group=${2:-}
  if ! getent passwd "$user" > /dev/null; then
    if [[ -n $group ]]; then
      useradd --system --no-create-home --home-dir / --shell /usr/sbin/nologin --gid "$group" "$user" || exit 1
    else
      useradd --system --no-create-home --home-dir / --shell /usr/sbin/nologin --user-group "$user" || exit 1
    fi
    shoal_log "made system user $user"
  fi
  run_as=(setpriv --reuid="$user" --regid="$(id -g "$user")" --init-groups --inh-caps=-all --)
}
user_of() {  # PROCESS-NAME: the OS user it runs as with --users (empty without)
  ((users)) || return 0
  echo "shoal-$1"
}
if [[ -z $domain ]]; then
  shoal_alloc_domain domain || exit 1
fi
if [[ -z $out ]]; then
  name=$(basename "$scenario" .yaml)
  out="$SHOAL_RUNS/$name-$(date +%Y%m%d-%H%M%S)-$$"
fi
mkdir -p "$out/logs" || exit 1
if ((users)); then
  getent group "$run_group" > /dev/null || groupadd --system "$run_group" || exit 1
  # The world and the observer write here; the logs stay the launcher's.
  chgrp "$run_group" "$out" && chmod 2775 "$out" || exit 1
  as_user shoal-world "$run_group"
  "${run_as[@]}" test -w "$out" -a -x "$SHOAL_BIN/shoal-world" -a -r "$scenario" ||
    die_usage "--users: shoal-world cannot write $out, run $SHOAL_BIN/shoal-world or read $scenario (their parent directories need o+x)"
fi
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
secure_for() {  # IDENTITY [OS_USER]: sets secure_args
  secure_args=()
  [[ -n $secure ]] || return 0
  local peers=()
  # The world gets the agents' certificates (public) to map a revoked serial to its robot.
  [[ $1 == world ]] && peers=(--peer-certificates)
  "$here/security/bundle-for-host.sh" "${peers[@]}" "$secure" "$creds_root/$1" "$1" > /dev/null || exit 2
  if [[ -n ${2:-} ]]; then
    chown -R "$2:" "$creds_root/$1" || exit 1
    chmod 700 "$creds_root/$1"
  fi
  secure_args=(--secure "$creds_root/$1")
}
printf '%s\n' "$effective_params" > "$out/params.yaml"

declare -A name_of=()  # pid -> process name
declare -A rc_of=()    # process name -> exit code
declare -A prog_of=()  # process name -> program path (for gdb)
declare -A cmd_of=()   # process name -> its command line, quoted (to restart it)
declare -A restarts_of=()
start_proc() {  # NAME LOGFILE CMD...
  local name=$1 log=$2 a
  shift 2
  cmd_of[$name]=$(printf '%q ' "$log" "$@")
  local cores=$out/logs/cores/$name
  mkdir -p "$cores"
  ((users)) && chown "shoal-$name" "$cores"
  for a in "$@"; do [[ $a == */shoal-* ]] && { prog_of[$name]=$a; break; }; done
  # start_delay (restarts): the subshell sleeps, then execs: the pid is the program's all along.
  (((${start_delay:-0} > 0)) && sleep "$start_delay"; shoal_exec_with_cores "$cores" "$@") >> "$log" 2>&1 &
  name_of[$!]=$name
  shoal_track $!
  echo "$! $name" >> "$out/logs/pids"  # lets a test clean up even if this script is killed
}
# Before SIGKILL: where each process that would not end is stuck.
backtrace_hung() {
  local pid
  for pid in "${!name_of[@]}"; do
    if shoal_backtrace_live "$pid" "$out/logs/${name_of[$pid]}.hang.txt"; then
      shoal_log "${name_of[$pid]} would not end: its threads' backtraces in $out/logs/${name_of[$pid]}.hang.txt"
      # The main thread comes last in gdb's list: where it waits, for a log kept after the run is gone.
      tail -n 40 "$out/logs/${name_of[$pid]}.hang.txt" | sed "s/^/  [${name_of[$pid]} hang] /" >&2
    fi
  done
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
observer_extended=0
only_observer_left() { ((${#name_of[@]} == 1)) && [[ ${name_of[*]} == observer ]]; }
escalate() {
  # An observer that has written summary.json is drawing the pictures of a
  # long run, not stuck: it gets up to 300 s more, once, so no file it was
  # asked to write is lost.
  if [[ $next_step == term ]] && ((!interrupted && !observer_extended)) && only_observer_left \
    && [[ -f $out/summary.json ]]; then
    observer_extended=1
    shoal_log "observer still writing the run's files: waiting up to 300 s more"
    arm 300 term
    return
  fi
  case $next_step in
    int) shoal_log "still running: ${name_of[*]}: SIGINT"; signal_all INT; arm 10 term ;;
    term) shoal_log "still running: ${name_of[*]}: SIGTERM"; signal_all TERM; arm 5 kill ;;
    kill) backtrace_hung; shoal_log "still running: ${name_of[*]}: SIGKILL"; signal_all KILL; timer_pid="" ;;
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
crl_forwarder=""
if [[ -n $secure ]]; then
  creds_root=$(mktemp -d "${TMPDIR:-/tmp}/shoal-credentials.XXXXXX") || exit 1
  # --users: the others may pass through, not list; each bundle is its owner's alone.
  ((users)) && chmod 711 "$creds_root"
  shoal_log "credentials bundles in $creds_root"
fi
# Revocation while running: a changed DIR/identity_ca.crl.pem reaches every
# bundle within 0.5 s (copied, then renamed: a reader never sees half a file).
forward_crl() {
  local src=$secure/identity_ca.crl.pem stamp=$creds_root/.crl-forwarded b
  touch "$stamp"
  while sleep 0.5; do
    # Builtin test only while nothing changed: a loaded machine forks slowly.
    [[ -f $src && $src -nt $stamp ]] || continue
    touch "$stamp"
    for b in "$creds_root/world" "$creds_root"/*/; do
      b=${b%/}
      [[ -d $b ]] || continue
      cmp -s "$src" "$b/identity_ca.crl.pem" && continue
      install -m 644 -o "$(stat -c %u "$b")" "$src" "$b/.crl.new" && mv -f "$b/.crl.new" "$b/identity_ca.crl.pem"
    done
  done
}

shoal_log "run directory $out, DDS domain $domain, $(wc -w <<< "$ids") robots"
shoal_log "programs in $SHOAL_BIN"
next_participant
as_user shoal-observer "$run_group"
secure_for observer "$(user_of observer)"
observer_args=()
if ((mcap)); then observer_args+=(--mcap); fi
start_proc observer "$out/logs/observer.log" "${run_as[@]}" "$SHOAL_BIN/shoal-observer" --out "$out" "${agent_common[@]}" \
  "${secure_args[@]}" "${pid_args[@]}" "${observer_args[@]}"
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
  as_user "shoal-agent-$id"
  if ((record_views)); then
    mkdir -p "$out/views"
    extra+=(--record-views "$out/views/agent-$id.csv")
    # --users: the file is made here and given to the agent, which cannot write the run directory.
    ((users)) && { : > "$out/views/agent-$id.csv"; chown "shoal-agent-$id:" "$out/views/agent-$id.csv"; }
  fi
  secure_for "agent_$id" "$(user_of "agent-$id")"
  start_proc "agent-$id" "$out/logs/agent-$id.log" \
    "${run_as[@]}" "$SHOAL_BIN/shoal-agent" --id "$id" --method "$method" "${params_args[@]}" "${extra[@]}" "${agent_common[@]}" \
    "${secure_args[@]}" "${pid_args[@]}"
done
as_user shoal-world "$run_group"
secure_for world "$(user_of world)"
world_args=(--scenario "$scenario" --out "$out" "${agent_common[@]}" "${secure_args[@]}" "${world_pid_args[@]}")
if ((realtime)); then
  world_args+=(--realtime)
  [[ -n $rate ]] && world_args+=(--rate "$rate")
fi
[[ -n $start_timeout ]] && world_args+=(--start-timeout "$start_timeout")
[[ -n $step_timeout ]] && world_args+=(--step-timeout "$step_timeout")
echo "world $(date +%s.%N)" >> "$out/logs/times"
start_proc world "$out/logs/world.log" "${run_as[@]}" "$SHOAL_BIN/shoal-world" "${world_args[@]}"
world_pid=$!
if [[ -n $secure ]]; then
  forward_crl &
  crl_forwarder=$!
  shoal_track "$crl_forwarder"
fi
began=$SECONDS

# Reap children as they end. Once the world is done the others have 30 s to
# follow it, then the escalation ladder starts.
process_ended() {  # PID RC
  local pid=$1 rc=$2 name=${name_of[$1]}
  unset "name_of[$pid]"
  rc_of[$name]=$rc
  ((rc == 0)) || shoal_log "$name exited with $rc (log: $out/logs/$name.log)"
  if shoal_crash_signal "$rc" && [[ -n ${prog_of[$name]:-} ]]; then
    if shoal_backtrace_from_core "${prog_of[$name]}" "$out/logs/cores/$name" "$out/logs/$name.backtrace.txt"; then
      shoal_log "$name crashed (signal $((rc - 128))): backtrace in $out/logs/$name.backtrace.txt"
    else
      shoal_log "$name crashed (signal $((rc - 128))): no backtrace: $(head -n 1 "$out/logs/$name.backtrace.txt")"
    fi
  fi
  [[ $pid == "$world_pid" && -z $timer_pid ]] && ((${#name_of[@]})) && arm 30 term
  if [[ $name == agent-* ]] && shoal_crash_signal "$rc" && ((${restarts_of[$name]:-0} < restart_crashed)) &&
    ((!interrupted)) && [[ -n ${name_of[$world_pid]:-} ]]; then
    restarts_of[$name]=$((${restarts_of[$name]:-0} + 1))
    [[ -f $out/logs/$name.backtrace.txt ]] && mv "$out/logs/$name.backtrace.txt" "$out/logs/$name.backtrace-${restarts_of[$name]}.txt"
    # After the dead participant's lease (4 s, deploy/qos/shoal.xml): a process
    # started while Fast DDS still holds it (same participant id and ports) can
    # stay matched and never receive (faults/agent_restart.sh).
    shoal_log "restarting $name in $restart_delay s (restart ${restarts_of[$name]} of at most $restart_crashed)"
    echo "--- restarted by launch-local.sh after exit $rc" >> "$out/logs/$name.log"
    local -a cmd
    eval "cmd=(${cmd_of[$name]})"
    # Over UDP only where the run has Fast DDS's default transports: a process
    # that takes a crashed one's shared-memory port can match and never receive,
    # even after the lease (the zombie port's segment is removed while the
    # others still write to it: Fast-DDS #2811, #5053, #4728). A Discovery
    # Server profile is UDPv4 only already.
    if [[ -z $transport ]] && ((!discovery_server)); then
      cmd+=(--transport udp)
      shoal_log "$name restarts over UDP only (Fast DDS 2.9.1's shared memory does not survive a crashed process)"
    fi
    start_delay=$restart_delay start_proc "$name" "${cmd[@]}"
  fi
  return 0
}
# Children that ended while a foreground command ran (gdb, above) are cleaned
# out of bash's job table and never reported by `wait -n`; `wait PID` still
# returns their status.
sweep_ended() {
  local pid rc
  for pid in "${!name_of[@]}"; do
    kill -0 "$pid" 2> /dev/null && continue
    rc=0
    wait "$pid" 2> /dev/null || rc=$?
    process_ended "$pid" "$rc"
  done
  if [[ -n $timer_pid ]] && ! kill -0 "$timer_pid" 2> /dev/null; then
    timer_pid=""
    escalate
  fi
}
while ((${#name_of[@]})); do
  sweep_ended
  ((${#name_of[@]})) || break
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
  process_ended "$done_pid" "$rc"
done
[[ -n $timer_pid ]] && { kill "$timer_pid" 2>/dev/null; wait "$timer_pid" 2>/dev/null; }
[[ -n $crl_forwarder ]] && { kill "$crl_forwarder" 2>/dev/null; wait "$crl_forwarder" 2>/dev/null; }
[[ -n $ds_pid ]] && shoal_stop_pids 5 "$ds_pid"
rmdir "$out"/logs/cores/* "$out/logs/cores" 2> /dev/null  # kept only where a core is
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
