#!/usr/bin/env bash
# One OS user per process (deploy/launch-local.sh --secure DIR --users, as root).
# While a secure real-time run of static.yaml goes on: every process runs as
# its own system user (shoal-world, shoal-observer, shoal-agent-<id>); each
# credentials bundle is owned by its process's user alone (0700, key 0600);
# as agent 1's user, agent 2's key.pem, the world's key, the full credentials
# directory and the CA keys are unreadable, while its own key is readable (the
# control: the refusals are not a wrong path); agent 1 cannot signal agent 2.
# The run must then complete like any secure run.
TEST_NAME=security_separate_users
source "$(dirname "$0")/common.sh"
require_secure_runtime
((EUID == 0)) || fail "this test needs root (the launcher makes system users); CI runs it as root"
command -v setpriv > /dev/null || fail "setpriv (util-linux) is required"

creds=$WORK/creds
make_credentials 13 "$creds"
chmod 700 "$creds"
chmod 711 "$WORK"  # the run directory below must be reachable by the processes' users
out=$WORK/run
SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$SHOAL_SOURCE/deploy/scenarios/static.yaml" \
  --secure "$creds" --users --domain "$DOMAIN" --out "$out" --realtime --rate 4 \
  > "$WORK/launch.log" 2>&1 &
launcher=$!
BG_PIDS+=("$launcher")
wait_agents_ready "$out" "$launcher"

# Every process as its own user, with its bundle its own.
while read -r pid name; do
  kill -0 "$pid" 2>/dev/null || fail "$name (pid $pid) is not running"
  user=$(ps -o user= -p "$pid" | tr -d ' ')
  want=shoal-$name
  [[ $user == "$want" ]] || fail "$name runs as $user, not $want"
  d=$(tr '\0' '\n' < "/proc/$pid/cmdline" | grep -A1 -x -- --secure | tail -1)
  [[ -d $d ]] || fail "$name has no --secure directory"
  [[ $(stat -c '%U %a' "$d") == "$want 700" ]] || fail "$name's bundle $d is $(stat -c '%U %a' "$d"), not '$want 700'"
  identity=$name
  [[ $name == agent-* ]] && identity=agent_${name#agent-}
  [[ $(stat -c '%U %a' "$d/$identity/key.pem") == "$want 600" ]] ||
    fail "$name's key is $(stat -c '%U %a' "$d/$identity/key.pem"), not '$want 600'"
  case $name in
    agent-1) bundle_1=$d; pid_1=$pid ;;
    agent-2) bundle_2=$d; pid_2=$pid ;;
    world) bundle_world=$d ;;
  esac
done < "$out/logs/pids"
pass "15 processes, each as its own user, each bundle (0700) and key (0600) its user's alone"

as_agent_1() { setpriv --reuid=shoal-agent-1 --regid="$(id -g shoal-agent-1)" --init-groups -- "$@"; }
as_agent_1 cat "$bundle_1/agent_1/key.pem" > /dev/null 2>&1 || fail "control: agent 1's user cannot read its own key"
pass "control: agent 1's user reads its own key"
for f in "$bundle_2/agent_2/key.pem" "$bundle_world/world/key.pem" "$creds/agent_2/key.pem" "$creds/ca/identity_ca.key.pem"; do
  if as_agent_1 cat "$f" > /dev/null 2>&1; then fail "agent 1's user can read $f"; fi
done
if as_agent_1 ls "$bundle_2" > /dev/null 2>&1; then fail "agent 1's user can list agent 2's bundle"; fi
pass "agent 1's user cannot read agent 2's or the world's key, the credentials directory or the CA keys"
if as_agent_1 kill -0 "$pid_2" 2> /dev/null; then fail "agent 1's user can signal agent 2 (pid $pid_2)"; fi
pass "agent 1's user cannot signal agent 2's process"

rc=0
wait "$launcher" || rc=$?
((rc == 0)) || { tail -n 30 "$WORK/launch.log" >&2; fail "the launcher exited $rc"; }
expect "$out/world.json" '.started and (.reason == "escaped" or .reason == "t_max") and .lost_robots == []' \
  "the secure run with one user per process went to its end, no robot lost"
[[ -s $out/trajectories.csv ]] || fail "the observer (as shoal-observer) wrote no trajectories.csv"
pass "the observer wrote the run's record as its own user"
