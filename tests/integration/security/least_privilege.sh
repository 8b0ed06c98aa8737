#!/usr/bin/env bash
# Least privilege for credentials. (1) bundle-for-host.sh writes into a fresh
# directory and refuses a non-empty one (it never keeps an earlier bundle's
# identities). (2) A local secure launch gives every process a private
# directory holding the CA certificates, the CRL, the signed governance and its
# own key, certificate and permissions only: checked on the running processes'
# own --secure arguments, no directory holds another identity or any CA key,
# none lies in the run directory, and all are gone when the launcher exits.
TEST_NAME=security_least_privilege
source "$(dirname "$0")/common.sh"
require_secure_runtime

bundle=$SHOAL_SOURCE/deploy/security/bundle-for-host.sh
creds=$WORK/creds
make_credentials 13 "$creds"

# (1)
"$bundle" "$creds" "$WORK/host-a" agent_1-2 > "$WORK/bundle.log" || fail "bundle into a fresh directory failed"
[[ $(cd "$WORK/host-a" && find . -name key.pem | sort | tr '\n' ' ') == "./agent_1/key.pem ./agent_2/key.pem " ]] ||
  fail "fresh bundle holds keys: $(cd "$WORK/host-a" && find . -name key.pem | tr '\n' ' ')"
before=$(cd "$WORK/host-a" && find . | sort | md5sum)
rc=0
"$bundle" "$creds" "$WORK/host-a" agent_3 > /dev/null 2> "$WORK/bundle-again.err" || rc=$?
((rc == 2)) || fail "bundle into a non-empty directory exited $rc, not 2"
grep -q "not empty" "$WORK/bundle-again.err" || fail "no reason given: $(cat "$WORK/bundle-again.err")"
[[ $(cd "$WORK/host-a" && find . | sort | md5sum) == "$before" ]] || fail "the refused bundle changed $WORK/host-a"
mkdir "$WORK/host-b" && touch "$WORK/host-b/.stale"
rc=0
"$bundle" "$creds" "$WORK/host-b" agent_3 > /dev/null 2>&1 || rc=$?
((rc == 2)) || fail "bundle into a directory with a stray file exited $rc, not 2"
pass "bundle-for-host.sh writes a fresh directory and refuses a non-empty one (exit 2, nothing changed)"

# (2) A real-time run long enough to look at the processes while they live.
out=$WORK/run
SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$SHOAL_SOURCE/deploy/scenarios/static.yaml" \
  --secure "$creds" --domain "$DOMAIN" --out "$out" --realtime --rate 4 --start-timeout 60 \
  > "$WORK/launch.log" 2>&1 &
launcher=$!
BG_PIDS+=("$launcher")
for ((i = 0; i < 300; i++)); do
  [[ -s $out/logs/pids ]] && (($(grep -c ' ' "$out/logs/pids") >= 15)) && break
  sleep 0.1
done
(($(grep -c ' ' "$out/logs/pids") >= 15)) || fail "the launcher did not start 15 processes"
sleep 1
declare -A dir_of=()
while read -r pid name; do
  kill -0 "$pid" 2>/dev/null || fail "$name (pid $pid) is not running"
  d=$(tr '\0' '\n' < "/proc/$pid/cmdline" | grep -A1 -x -- --secure | tail -1)
  [[ -n $d && -d $d ]] || fail "$name has no --secure directory"
  case $name in
    agent-*) identity=agent_${name#agent-} ;;
    *) identity=$name ;;
  esac
  [[ $d != "$out"* && $d != "$creds"* ]] || fail "$name's credentials $d lie in the run or the full credentials directory"
  keys=$(cd "$d" && find . -name '*key*' | sort | tr '\n' ' ')
  [[ $keys == "./$identity/key.pem " ]] || fail "$name's directory holds keys: $keys"
  for ca_key in "$creds"/ca/*key*.pem; do
    cmp -s "$ca_key" "$d/$identity/key.pem" && fail "$name's key is a CA key"
  done
  ! grep -rlq "PRIVATE KEY" --exclude=key.pem "$d" || fail "$name's directory holds a private key outside key.pem"
  dirs=$(cd "$d" && find . -mindepth 1 -type d | sort | tr '\n' ' ')
  if [[ $name == world ]]; then
    # The agents' public certificates (to act on a CRL changed mid-run), nothing else.
    [[ $dirs == "./peers ./world " ]] || fail "the world's directory holds: $dirs"
    [[ $(cd "$d/peers" && ls | tr '\n' ' ') == "$(cd "$creds" && for c in agent_*/cert.pem; do echo "${c%/cert.pem}.cert.pem"; done | sort | tr '\n' ' ')" ]] ||
      fail "the world's peers/ holds $(ls "$d/peers" | tr '\n' ' ')"
  else
    [[ $dirs == "./$identity " ]] || fail "$name's directory holds identities: $dirs"
  fi
  [[ $(stat -c %a "$(dirname "$d")") == 700 ]] || fail "$(dirname "$d") is not private (mode $(stat -c %a "$(dirname "$d")"))"
  dir_of[$name]=$d
done < "$out/logs/pids"
((${#dir_of[@]} == 15)) || fail "looked at ${#dir_of[@]} processes, not 15"
pass "15 processes, each with only its own key and certificate and the CA certificates (no CA key)"
rc=0
wait "$launcher" || rc=$?
root=$(dirname "${dir_of[world]}")
[[ ! -e $root ]] || fail "the private credentials $root are still there after the launcher exited ($rc)"
pass "the private credential directories are removed at exit (launcher exit $rc)"
((rc == 0)) || fail "the secure run failed (exit $rc): $(tail -3 "$WORK/launch.log")"
pass "the secure run with per-process credentials completed"
