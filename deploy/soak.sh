#!/usr/bin/env bash
# Soak: one long real-time run on this host, watched from outside. Every --every seconds it
# samples each process's PSS (/proc/PID/smaps_rollup) and open file descriptors (/proc/PID/fd),
# and at the end it reports their growth, the world's stale and missing commands, and whether
# the observer's record is whole.
#
#   deploy/soak.sh [--duration S] [--agents N] [--every S] [--out DIR] [--bin DIR]
#                  [--transport T] [--domain D] [--warmup S]
#                  [--max-agent-growth-kb K] [--max-fd-growth F] [--max-stale-fraction X]
#                  [--max-record-kb-per-robot-step B]
#
#   --duration S   real (= simulated) seconds of the run, default 1800
#   --agents N     robots, default 64 (the moving scenario scaled to N, as deploy/bench.sh does,
#                  with no early end: the run lasts --duration)
#   --every S      seconds between two samples, default 10
#   --warmup S     growth is measured from the first sample at or after S seconds into the
#                  run (start-up allocates: discovery, pools, the controller's map), default 30
#   --transport T  udp (default), default (SHM + UDP) or shm, as launch-local.sh
#   --out DIR      default runs/soak-<N>-<S>s; DIR/soak.json (figures and verdicts),
#                  DIR/samples.csv (t_s,role,pid,pss_kb,fds), DIR/run (the run directory)
#   bounds (a verdict each; exit 1 when one fails):
#     --max-agent-growth-kb K   PSS growth of the largest-growing agent after warm-up, default 512
#     --max-fd-growth F         fd growth of any process after warm-up, default 8
#     --max-stale-fraction X    the world's stale commands (answers that came a tick late) as a
#                  fraction of all commands (N x steps), default 0.01
#     --max-record-kb-per-robot-step B  the world's and the observer's PSS growth per robot and
#                  step after warm-up, in kB, default 0.5: both keep the whole run in memory by
#                  design (the world's record topics are keep-all so a late observer gets the
#                  whole run; the observer keeps the run for its summary and pictures), which
#                  measured 0.08 kB per robot and step at N = 16; growth far above it is a leak
#
# Not a CI test itself (30 minutes); tests/integration/faults/soak_short.sh runs 2 minutes.
# Every process it starts is stopped by PID on exit. Exit code: 0 when the run ended and every
# bound held, 1 otherwise, 2 on bad arguments.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/lib/processes.sh"
source "$here/lib/scaled_scenario.sh"
usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die_usage() { echo "soak: $*" >&2; echo "Usage: deploy/soak.sh [--duration S] [--agents N] [--every S] [--out DIR] ... (--help)" >&2; exit 2; }

duration=1800 agents=64 every=10 warmup=30 out="" transport=udp domain=""
max_agent_kb=512 max_fd=8 max_stale=0.01 max_record_kb=0.5
posint() { [[ $2 =~ ^[1-9][0-9]*$ ]] || die_usage "$1 must be a positive integer, not '$2'"; }
number() { [[ $2 =~ ^[0-9]+([.][0-9]+)?$ ]] || die_usage "$1 must be a non-negative number, not '$2'"; }
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --version) "$SHOAL_BIN/shoal-world" --version 2> /dev/null | sed 's/^shoal-world/soak.sh/' || echo "soak.sh (shoal)"; exit 0 ;;
    --duration) posint "$1" "${2:-}"; duration=$2; shift ;;
    --agents) posint "$1" "${2:-}"; agents=$2; shift ;;
    --every) posint "$1" "${2:-}"; every=$2; shift ;;
    --warmup) number "$1" "${2:-}"; warmup=$2; shift ;;
    --out) out=${2:?--out needs a directory}; shift ;;
    --bin) SHOAL_BIN=${2:?--bin needs a directory}; shift ;;
    --transport) [[ ${2:-} =~ ^(udp|default|shm)$ ]] || die_usage "--transport must be udp, default or shm"; transport=$2; shift ;;
    --domain) [[ ${2:-} =~ ^[0-9]+$ ]] || die_usage "--domain must be a number"; domain=$2; shift ;;
    --max-agent-growth-kb) number "$1" "${2:-}"; max_agent_kb=$2; shift ;;
    --max-fd-growth) number "$1" "${2:-}"; max_fd=$2; shift ;;
    --max-stale-fraction) number "$1" "${2:-}"; max_stale=$2; shift ;;
    --max-record-kb-per-robot-step) number "$1" "${2:-}"; max_record_kb=$2; shift ;;
    *) die_usage "unknown argument $1" ;;
  esac
  shift
done
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) + 2 * float(sys.argv[2]) < float(sys.argv[3]) else 1)" \
  "$warmup" "$every" "$duration" || die_usage "--duration must leave at least two samples after --warmup"
for b in shoal-world shoal-agent shoal-observer; do [[ -x $SHOAL_BIN/$b ]] || { echo "soak: $SHOAL_BIN/$b is not built" >&2; exit 2; }; done
command -v jq > /dev/null || { echo "soak: jq is required" >&2; exit 2; }
out=${out:-$SHOAL_RUNS/soak-$agents-${duration}s}
[[ ! -e $out/run ]] || die_usage "$out/run exists: choose another --out"
mkdir -p "$out" || exit 2
trap shoal_on_exit EXIT
trap 'exit 130' INT TERM
[[ -n $domain ]] || { shoal_alloc_domain domain || { echo "soak: no free DDS domain id" >&2; exit 1; }; }

# The moving scenario scaled to N robots (as deploy/bench.sh), lasting the whole duration.
scenario=$out/scenario.yaml
scaled_scenario "$agents" "$duration" "$scenario" --name "soak-$agents" --end-after-escape 100000 \
  --about "the moving scenario scaled to $agents robots, no early end"

run=$out/run
shoal_log "soak: N=$agents for $duration s (real time), samples every $every s, into $out"
"$here/launch-local.sh" "$scenario" --realtime --out "$run" --domain "$domain" --log-level warn \
  --transport "$transport" --start-timeout 180 --bin "$SHOAL_BIN" > "$out/launch.log" 2>&1 &
lpid=$!
shoal_track "$lpid"
until [[ -f $run/logs/pids ]] || ! shoal_alive "$lpid"; do sleep 0.1; done
shoal_track_pidfile "$run/logs/pids"

# Samples: role by the program name (world, observer, agent), fds counted in /proc.
echo "t_s,role,pid,pss_kb,fds" > "$out/samples.csv"
t_start=""
sample() {
  local t=$1 pid name pss fds
  while read -r pid name; do
    [[ $pid =~ ^[0-9]+$ && -r /proc/$pid/smaps_rollup ]] || continue
    pss=$(awk '/^Pss:/ {print $2; exit}' "/proc/$pid/smaps_rollup" 2> /dev/null) || continue
    [[ -n $pss ]] || continue
    fds=$(find "/proc/$pid/fd" -mindepth 1 -maxdepth 1 2> /dev/null | wc -l)
    case $name in *world*) name=world ;; *observer*) name=observer ;; *agent*) name=agent ;; *) continue ;; esac
    echo "$t,$name,$pid,$pss,$fds" >> "$out/samples.csv"
  done < "$run/logs/pids"
}
# The clock starts when the world's loop runs (its first step is in the record).
while shoal_alive "$lpid" && ! [[ -s $run/trajectories.csv && $(wc -l < "$run/trajectories.csv") -gt 1 ]]; do sleep 0.2; done
t_start=$(date +%s.%N)
next=0
while shoal_alive "$lpid"; do
  now=$(date +%s.%N)
  t=$(python3 -c "import sys; print(round(float(sys.argv[1]) - float(sys.argv[2]), 1))" "$now" "$t_start")
  if python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) >= float(sys.argv[2]) else 1)" "$t" "$next"; then
    sample "$t"
    next=$((next + every))
  fi
  sleep 1
done
rc=0
wait "$lpid" || rc=$?
[[ -f $run/world.json ]] || { echo "soak: the run wrote no world.json (exit $rc; see $out/launch.log)" >&2; exit 1; }

# Figures and verdicts.
python3 - "$out" "$run" "$warmup" "$max_agent_kb" "$max_fd" "$max_stale" "$max_record_kb" "$agents" "$rc" << 'EOF'
import csv, json, sys
out, run, warmup = sys.argv[1], sys.argv[2], float(sys.argv[3])
max_agent_kb, max_fd, max_stale, max_rec = (float(x) for x in sys.argv[4:8])
n, launch_rc = int(sys.argv[8]), int(sys.argv[9])
world = json.load(open(f"{run}/world.json"))
summary = json.load(open(f"{run}/summary.json")) if __import__("os").path.exists(f"{run}/summary.json") else {}
rows = list(csv.DictReader(open(f"{out}/samples.csv")))
by_pid = {}
for r in rows:
    by_pid.setdefault((r["role"], r["pid"]), []).append((float(r["t_s"]), int(r["pss_kb"]), int(r["fds"])))
def growth(series):
    after = [s for s in series if s[0] >= warmup]
    if len(after) < 2: return None
    return after[0], after[-1]
steps = world.get("steps", 0)
dt = 0.1
report = {"schema": "shoal.soak/1", "agents": n, "steps": steps, "warmup_s": warmup,
          "launch_exit": launch_rc, "stale_commands": world.get("stale_commands"),
          "missing_commands": world.get("missing_commands"), "lost_robots": world.get("lost_robots"),
          "record_complete": summary.get("complete"), "processes": {}, "verdicts": {}}
agent_growth, fd_growth, rec = [], [], {}
for (role, pid), series in by_pid.items():
    g = growth(series)
    if not g: continue
    (t0, p0, f0), (t1, p1, f1) = g
    d_steps = max(1.0, (t1 - t0) / dt)
    entry = {"pid": int(pid), "from_s": t0, "to_s": t1, "pss_kb": [p0, p1], "pss_growth_kb": p1 - p0,
             "fds": [f0, f1], "fd_growth": f1 - f0, "pss_max_kb": max(s[1] for s in series),
             "fds_max": max(s[2] for s in series)}
    if role in ("world", "observer"):
        entry["growth_kb_per_robot_step"] = (p1 - p0) / d_steps / n
        rec[role] = entry["growth_kb_per_robot_step"]
        report["processes"][role] = entry
    else:
        agent_growth.append(p1 - p0)
        report["processes"].setdefault("agents", []).append(entry)
    fd_growth.append(f1 - f0)
minutes = steps * dt / 60.0
stale = world.get("stale_commands", 0) or 0
stale_per_min = stale / minutes if minutes > 0 else 0.0
stale_fraction = stale / (n * steps) if steps > 0 else 1.0
report["stale_per_min"] = stale_per_min
report["stale_fraction"] = stale_fraction
agents = report["processes"].get("agents", [])
if agents:
    report["agents_pss_growth_kb"] = {"max": max(agent_growth), "median": sorted(agent_growth)[len(agent_growth) // 2]}
    report["agents_pss_kb_end"] = {"max": max(a["pss_kb"][1] for a in agents), "median": sorted(a["pss_kb"][1] for a in agents)[len(agents) // 2]}
v = report["verdicts"]
v["run_ended"] = launch_rc == 0 and summary.get("end_reason") == "t_max"
v["every_agent_sampled"] = len(agents) == n
v["agent_pss_growth"] = bool(agents) and max(agent_growth) <= max_agent_kb
v["fd_growth"] = bool(fd_growth) and max(fd_growth) <= max_fd
v["stale_commands"] = stale_fraction <= max_stale
v["record_growth"] = all(rec.get(r, 1e9) <= max_rec for r in ("world", "observer"))
v["record_complete"] = summary.get("complete") is True and summary.get("steps") == steps
report["bounds"] = {"max_agent_growth_kb": max_agent_kb, "max_fd_growth": max_fd, "max_stale_fraction": max_stale,
                    "max_record_kb_per_robot_step": max_rec}
json.dump(report, open(f"{out}/soak.json", "w"), indent=2)
w, o = report["processes"].get("world", {}), report["processes"].get("observer", {})
print(f"soak N={n}: {steps} steps ({steps * dt:.0f} s), stale commands {world.get('stale_commands')} "
      f"({stale_per_min:.1f}/min, {100 * stale_fraction:.2f} % of commands), missing {world.get('missing_commands')}, lost {world.get('lost_robots')}")
for name, e in (("world", w), ("observer", o)):
    if e: print(f"  {name:9s} PSS {e['pss_kb'][0]} -> {e['pss_kb'][1]} kB ({e.get('growth_kb_per_robot_step', 0):.3f} kB/robot/step), fds {e['fds'][0]} -> {e['fds'][1]}")
if agents:
    print(f"  agents    PSS growth max {max(agent_growth)} kB, median {report['agents_pss_growth_kb']['median']} kB; "
          f"end PSS median {report['agents_pss_kb_end']['median']} kB; fd growth max {max(fd_growth)}")
for k, ok in v.items(): print(f"  {'ok  ' if ok else 'FAIL'} {k}")
sys.exit(0 if all(v.values()) else 1)
EOF
