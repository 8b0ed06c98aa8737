# Shared by the DDS-Security tests (sourced): loud failures, a unique domain, a private work
# directory, background processes stopped by PID on exit, probe runs and JSON checks.
set -euo pipefail

: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"

readonly TEST_NAME=${TEST_NAME:-$(basename "$0" .sh)}
readonly PROBE=$SHOAL_BIN/shoal-secure-probe
readonly MAKE_CREDENTIALS=$SHOAL_SOURCE/deploy/security/make-credentials.sh

fail() { echo "FAIL [$TEST_NAME]: $*" >&2; exit 1; }
pass() { echo "ok   [$TEST_NAME]: $*"; }

for tool in jq openssl; do
  command -v "$tool" >/dev/null || fail "$tool is required"
done
[[ -x $PROBE ]] || fail "$PROBE not built (target shoal-secure-probe)"
[[ -x $MAKE_CREDENTIALS ]] || fail "$MAKE_CREDENTIALS missing or not executable"

# A domain id of our own, reserved (flock) for this shell's lifetime by the shared helper, so
# parallel tests never meet. Each test also makes its own CAs: even a shared domain could not
# authenticate across tests.
source "$SHOAL_SOURCE/tests/integration/lib.sh"
shoal_alloc_domain DOMAIN || fail "no free DDS domain id"
export DOMAIN

WORK=$(mktemp -d "${TMPDIR:-/tmp}/shoal-$TEST_NAME.XXXXXX")
BG_PIDS=()

# stop_pid PID: SIGTERM, then SIGKILL after 5 s; reaps it. Safe to call twice.
stop_pid() {
  local pid=$1 i
  kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null || true; return 0; }
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 50; i++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}

cleanup() {
  local rc=$? pid
  for pid in "${BG_PIDS[@]}"; do stop_pid "$pid"; done
  # A failed test keeps its logs: secure start-up failures are rare and need them.
  if [[ ${KEEP_WORK:-0} == 1 ]] || ((rc != 0)); then
    echo "work directory kept: $WORK" >&2
  else
    rm -rf "$WORK"
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# make_credentials N DIR [options]: a fresh credential set for this test.
make_credentials() {
  "$MAKE_CREDENTIALS" "$@" >"$WORK/make-credentials.log" 2>&1 || {
    cat "$WORK/make-credentials.log" >&2
    fail "make-credentials.sh $* failed"
  }
}

# probe OUT.json ARGS...: run the probe in the foreground on our domain; its report goes to OUT.json.
probe() {
  local out=$1
  shift
  "$PROBE" --domain "$DOMAIN" "$@" >"$out" 2>"${out%.json}.err" || {
    cat "${out%.json}.err" >&2
    fail "probe $* exited non-zero"
  }
}

# probe_bg OUT.json ARGS...: the same in the background; its PID is in PROBE_PID.
probe_bg() {
  local out=$1
  shift
  "$PROBE" --domain "$DOMAIN" "$@" >"$out" 2>"${out%.json}.err" &
  PROBE_PID=$!
  BG_PIDS+=("$PROBE_PID")
}

# wait_probe PID: the background probe must finish by itself and succeed.
wait_probe() {
  local rc=0
  wait "$1" || rc=$?
  ((rc == 0)) || fail "background probe (pid $1) exited $rc"
}

# expect FILE JQ_EXPR WHAT: the jq expression must be true on FILE's JSON.
expect() {
  local file=$1 expr=$2 what=$3
  [[ -s $file ]] || fail "$what: no report in $file"
  if ! jq -e "$expr" "$file" >/dev/null; then
    echo "--- $file:" >&2
    cat "$file" >&2
    echo "--- ${file%.json}.err (last lines):" >&2
    grep -v 'No key material yet' "${file%.json}.err" 2>/dev/null | tail -n 15 >&2 || true
    fail "$what (check: $expr)"
  fi
  pass "$what"
}

# unique_marker WORD: a marker no other run can contain.
unique_marker() { echo "$1-$$-$RANDOM$RANDOM"; }

# require_secure_runtime: the distributed runtime with --secure on every process and on the
# launcher. Without it the runtime tests fail here, loudly; they never skip.
require_secure_runtime() {
  local b
  for b in shoal-world shoal-agent shoal-observer; do
    [[ -x $SHOAL_BIN/$b ]] || fail "$SHOAL_BIN/$b is not built: this test needs the distributed runtime"
    "$SHOAL_BIN/$b" --help 2>&1 | grep -q -- '--secure' ||
      fail "$b has no --secure option yet: this test needs the runtime with DDS-Security"
  done
  "$SHOAL_SOURCE/deploy/launch-local.sh" --help 2>&1 | grep -q -- '--secure' ||
    fail "deploy/launch-local.sh has no --secure option yet: this test needs it"
}

# wait_agents_ready RUN LAUNCHER_PID: wait (at most 180 s) until the world of the run in directory
# RUN has every agent ("agents ready" in RUN/logs/world.log); fails the test, with the last lines
# of $WORK/launch.log, when the launcher ends or the time runs out first.
wait_agents_ready() {
  local out=$1 launcher=$2 i
  for ((i = 0; i < 1800; i++)); do
    grep -q "agents ready" "$out/logs/world.log" 2>/dev/null && break
    kill -0 "$launcher" 2>/dev/null || break
    sleep 0.1
  done
  grep -q "agents ready" "$out/logs/world.log" 2>/dev/null || { tail -n 20 "$WORK/launch.log" >&2; fail "the run never started"; }
}

# launch NAME ARGS...: one distributed run through deploy/launch-local.sh on our domain, its run
# directory $WORK/NAME; fails the test when the run fails. Wall time in $WORK/NAME.wall_s.
launch() {
  local name=$1 rc=0 t0 t1
  shift
  t0=$(date +%s.%N)
  SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$@" --domain "$DOMAIN" --out "$WORK/$name" \
    >"$WORK/$name.launch.log" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l >"$WORK/$name.wall_s"
  if ((rc != 0)); then
    tail -n 30 "$WORK/$name.launch.log" >&2
    # the processes that logged an error or died, with their last lines (at most 3 of them)
    local log shown=0
    for log in $(grep -l -iE 'terminate called|abort|\[error\]|\[critical\]' "$WORK/$name"/logs/*.log 2>/dev/null); do
      ((shown++ < 3)) || break
      echo "--- $log (last 20 lines)" >&2
      tail -n 20 "$log" >&2
    done
    fail "run $name (launch-local.sh $*) exited $rc; logs in $WORK/$name/logs"
  fi
}
