#!/usr/bin/env bash
# handshake_race.sh [--agents N] [--trials T] [--retry-after S] [--stagger S] [--bin DIR]:
# reproduces the Fast DDS 2.9.1 behaviour where, with many secure participants starting together,
# one world<->agent pair sometimes never authenticates (no error logged; upstream data race fixed in
# 2.10+, eProsima/Fast-DDS#4188). Each trial: one probe with the world's credentials writing every
# agent's sensor topic, N probes with agent credentials waiting for their first view. Prints, per
# trial, how many agents never got one, and how many extra participants --retry-after added.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../../.." && pwd)
agents=13 trials=5 retry=0 stagger=0 bin=${SHOAL_BIN:-$root/build/bin}
while (($#)); do
  case $1 in
    -h|--help) sed -n '2,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --agents) agents=${2:?}; shift ;;
    --trials) trials=${2:?}; shift ;;
    --retry-after) retry=${2:?}; shift ;;
    --stagger) stagger=${2:?}; shift ;;
    --bin) bin=${2:?}; shift ;;
    *) echo "handshake_race.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
probe=$bin/shoal-secure-probe
[[ -x $probe ]] || { echo "handshake_race.sh: $probe not built" >&2; exit 2; }
command -v jq >/dev/null || { echo "handshake_race.sh: jq is required" >&2; exit 2; }

source "$root/tests/integration/lib.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/shoal-handshake-race.XXXXXX")
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null; rm -rf "$work"' EXIT
"$root/deploy/security/make-credentials.sh" "$agents" "$work/creds" >/dev/null
shoal_alloc_domain domain

echo "agents=$agents retry_after=${retry}s stagger=${stagger}s load=$(cut -d' ' -f1 /proc/loadavg)"
failed_trials=0
for ((t = 1; t <= trials; t++)); do
  args=()
  for ((i = 1; i <= agents; i++)); do args+=(--write "rt/shoal/agent_$i/sensor" --read "rt/shoal/agent_$i/cmd"); done
  wait_s=$(echo "$agents * $stagger + 12" | bc -l)
  "$probe" --domain "$domain" --secure "$work/creds" --identity world --name shoal-world "${args[@]}" \
    --payload VIEW --duration "$wait_s" >"$work/world.json" 2>"$work/world.err" &
  pids=($!)
  for ((i = 1; i <= agents; i++)); do
    "$probe" --domain "$domain" --secure "$work/creds" --identity "agent_$i" --name "shoal-agent-$i" \
      --read "rt/shoal/agent_$i/sensor" --write "rt/shoal/agent_$i/cmd" --marker VIEW --duration 11 \
      --stop-when received --linger "$wait_s" --retry-after "$retry" >"$work/a$i.json" 2>"$work/a$i.err" &
    pids+=($!)
    [[ $stagger == 0 ]] || sleep "$stagger"
  done
  # A participant that Fast DDS cannot delete (2.9.1 deadlock) must not stall the script.
  deadline=$((SECONDS + ${wait_s%.*} + 30))
  for p in "${pids[@]}"; do
    while kill -0 "$p" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.2; done
    kill -0 "$p" 2>/dev/null && { echo "  pid $p still running after the trial: SIGKILL"; kill -KILL "$p"; }
    wait "$p" 2>/dev/null || true
  done
  missing=0 recreated=0
  for ((i = 1; i <= agents; i++)); do
    jq -e '.readers[0].marker_samples > 0' "$work/a$i.json" >/dev/null 2>&1 || missing=$((missing + 1))
    recreated=$((recreated + $(jq '.attempts - 1' "$work/a$i.json" 2>/dev/null || echo 0)))
  done
  ((missing == 0)) || failed_trials=$((failed_trials + 1))
  echo "trial $t: $missing of $agents agents never got a view; $recreated participants added (--retry-after)"
done
echo "$failed_trials of $trials trials had an agent that never got a view"
