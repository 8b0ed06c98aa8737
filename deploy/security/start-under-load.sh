#!/usr/bin/env bash
# start-under-load.sh [--busy B] [--runs R] [--creds DIR] [--out DIR] [SCENARIO] [-- LAUNCH-OPTIONS...]
# Secure start success under an oversubscribed machine: starts B busy loops
# (nice 10, stopped by PID at exit), then R secure lock-step launches of
# SCENARIO (default deploy/scenarios/static.yaml) one after another with
# deploy/launch-local.sh --secure, and prints per run whether the world started
# (world.json "started"), its start barrier and the agents' re-joins, then
# "started K of R". Credentials are made in --creds (default: a fresh
# directory under --out). Exit 0 when every run started, 1 otherwise.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../lib/processes.sh"
usage() { sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
busy=6 runs=5 creds="" out="" scenario=$here/../scenarios/static.yaml extra=()
while (($#)); do
  case $1 in
    -h | --help) usage; exit 0 ;;
    --busy) busy=${2:?}; shift ;;
    --runs) runs=${2:?}; shift ;;
    --creds) creds=${2:?}; shift ;;
    --out) out=${2:?}; shift ;;
    --) shift; extra=("$@"); break ;;
    -*) echo "start-under-load: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) scenario=$1 ;;
  esac
  shift
done
[[ $busy =~ ^[0-9]+$ && $runs =~ ^[1-9][0-9]*$ ]] || { echo "start-under-load: --busy and --runs take counts" >&2; exit 2; }
[[ -f $scenario ]] || { echo "start-under-load: scenario $scenario does not exist" >&2; exit 2; }
[[ -x ${SHOAL_BIN:-}/shoal-world ]] || { echo "start-under-load: ${SHOAL_BIN:-(SHOAL_BIN unset)}/shoal-world not found (build first, or set SHOAL_BIN)" >&2; exit 2; }
out=${out:-$(mktemp -d "${TMPDIR:-/tmp}/shoal-start-under-load.XXXXXX")}
mkdir -p "$out"
n=$(wc -w <<< "$("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error)")
if [[ -z $creds ]]; then
  creds=$out/creds
  "$here/make-credentials.sh" "$n" "$creds" > "$out/make-credentials.log" 2>&1 || { cat "$out/make-credentials.log" >&2; exit 1; }
fi

loops=()
stop_loops() { ((${#loops[@]})) && kill "${loops[@]}" 2> /dev/null; wait 2> /dev/null; }
trap stop_loops EXIT
trap 'exit 130' INT TERM
for ((i = 0; i < busy; i++)); do
  nice -n 10 bash -c 'while :; do :; done' &
  loops+=($!)
done

started=0
for ((r = 1; r <= runs; r++)); do
  run=$out/run-$r
  t0=$SECONDS
  "$here/../launch-local.sh" "$scenario" --secure "$creds" --out "$run" "${extra[@]}" > "$run.log" 2>&1
  rc=$?
  ok=$(jq -r '.started' "$run/world.json" 2> /dev/null || echo false)
  [[ $ok == true ]] && started=$((started + 1))
  rejoins=$(grep -h -c "joining again" "$run"/logs/agent-*.log 2> /dev/null | paste -sd+ | bc)
  printf 'run %d: started %s, exit %d, start barrier %s s, %s agent re-joins, %d s wall, load %s\n' "$r" "$ok" "$rc" \
    "$(jq -r '.start_wait_s | . * 10 | round / 10' "$run/world.json" 2> /dev/null || echo '?')" "${rejoins:-0}" \
    $((SECONDS - t0)) "$(cut -d' ' -f1 /proc/loadavg)"
done
echo "started $started of $runs (busy loops: $busy, scenario $(basename "$scenario"), $n agents)"
((started == runs))
