# Shared shell code of the deploy scripts (launch-local.sh, bench.sh,
# hosts/launch-host.sh) and, through tests/integration/lib.sh, of the tests:
# DDS domain ids and the processes a script starts. Source it; it defines
# functions only (plus SHOAL_SOURCE/SHOAL_BIN/SHOAL_RUNS defaults).
#
#   shoal_log MSG...            a time-stamped line on stderr
#   shoal_alloc_domain VAR      reserve a DDS domain id for this shell's lifetime
#   shoal_track PID...          remember processes to stop on exit
#   shoal_track_pidfile FILE    also stop the shoal processes listed in FILE
#                               (launch-local.sh writes RUN/logs/pids)
#   shoal_alive PID             the process runs (and is no zombie)
#   shoal_stop_tracked [GRACE]  SIGTERM, then SIGKILL after GRACE seconds
#   shoal_stop_pids GRACE PID...  the same for the given processes
#   shoal_on_exit               an EXIT trap: stop tracked processes

SHOAL_SOURCE=${SHOAL_SOURCE:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
# From the source tree the programs are in build/bin and runs go to runs/; from
# an installed tree (SHOAL_SOURCE is then PREFIX/share/shoal) they are in
# PREFIX/bin and runs go to ./runs.
if [[ -f $SHOAL_SOURCE/CMakeLists.txt ]]; then
  SHOAL_BIN=${SHOAL_BIN:-$SHOAL_SOURCE/build/bin}
  SHOAL_RUNS=${SHOAL_RUNS:-$SHOAL_SOURCE/runs}
else
  SHOAL_BIN=${SHOAL_BIN:-$(cd "$SHOAL_SOURCE/../../bin" 2>/dev/null && pwd)}
  SHOAL_RUNS=${SHOAL_RUNS:-$PWD/runs}
fi
SHOAL_TRACKED_PIDS=()
SHOAL_TRACKED_PIDFILES=()

shoal_log() { printf '[%s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }

# Reserves a domain id in 1..232 (the default port mapping's range; 0 is left
# to whoever runs without --domain) with an flock held on a descriptor of this
# shell; children inherit it, so the id stays taken while any of them lives.
# The first id tried is derived from the caller's name and PID, so parallel
# tests start far apart.
shoal_alloc_domain() {
  local -n out_var=$1
  local dir=${SHOAL_DOMAIN_LOCKS:-${TMPDIR:-/tmp}/shoal-domain-locks}
  mkdir -p "$dir"
  local seed
  seed=$(printf '%s-%s' "${BASH_SOURCE[1]:-shell}" "$$" | cksum | cut -d' ' -f1)
  local i id fd
  for ((i = 0; i < 232; i++)); do
    id=$(( (seed + i) % 232 + 1 ))
    exec {fd}>"$dir/$id.lock"
    if flock -n "$fd"; then
      out_var=$id
      SHOAL_DOMAIN_FD=$fd
      return 0
    fi
    exec {fd}>&-
  done
  shoal_log "no free DDS domain id in 1..232"
  return 1
}

shoal_track() { SHOAL_TRACKED_PIDS+=("$@"); }
shoal_track_pidfile() { SHOAL_TRACKED_PIDFILES+=("$@"); }

# PIDs listed in the tracked pid files ("PID NAME" lines) that still run a
# shoal program: a recycled PID of some other program is never touched.
shoal_pidfile_pids() {
  local f pid rest
  for f in "${SHOAL_TRACKED_PIDFILES[@]}"; do
    [[ -f $f ]] || continue
    while read -r pid rest; do
      [[ $pid =~ ^[0-9]+$ ]] || continue
      tr '\0' ' ' 2> /dev/null < "/proc/$pid/cmdline" | grep -q 'shoal-' && echo "$pid"
    done < "$f"
  done
}

shoal_alive() { kill -0 "$1" 2>/dev/null && [[ $(ps -o stat= -p "$1" 2>/dev/null) != Z* ]]; }

# Stops every tracked process still running: SIGTERM, then SIGKILL for those
# still alive after GRACE seconds (default 5). Processes of tracked pid files
# come last, so a launcher killed before it could clean up leaves nothing.
shoal_stop_tracked() {
  local grace=${1:-5}
  shoal_stop_pids "$grace" "${SHOAL_TRACKED_PIDS[@]}"
  shoal_stop_pids "$grace" $(shoal_pidfile_pids)
}

shoal_stop_pids() {
  local grace=$1 pid left=()
  shift
  for pid in "$@"; do
    if shoal_alive "$pid"; then
      kill -TERM "$pid" 2>/dev/null
      left+=("$pid")
    fi
  done
  ((${#left[@]})) || return 0
  local deadline=$((SECONDS + grace))
  while ((SECONDS < deadline)); do
    local any=0
    for pid in "${left[@]}"; do shoal_alive "$pid" && any=1; done
    ((any)) || break
    sleep 0.1
  done
  for pid in "${left[@]}"; do
    if shoal_alive "$pid"; then
      shoal_log "pid $pid ignored SIGTERM for ${grace}s: SIGKILL"
      kill -KILL "$pid" 2>/dev/null
    fi
  done
  for pid in "${left[@]}"; do wait "$pid" 2>/dev/null; done
  return 0
}

shoal_on_exit() {
  local rc=$?
  shoal_stop_tracked 5
  exit $rc
}
