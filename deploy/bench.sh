#!/usr/bin/env bash
# shoal's benchmarks (BINN kernel, shoal-sim, study, lock-step and real-time DDS runs against
# a bare Fast DDS harness), measured in one run and printed as one table.
#
#   deploy/bench.sh [--quick] [--out DIR] [--bin DIR] [--sections LIST]
#       [--ns "13 32 64 128 256"] [--realtime-seconds S] [--realtime-ns "32 64 128 256"]
#       [--qos FILE]   (default deploy/qos/shoal.xml: shoal and the harness both load it)
#       [--transport T] (udp, default = SHM + UDP, shm; both get it; udp as launch-local.sh, and
#                       UDPv4 only with the Discovery Server above 48 agents)
#       [--profile]    (lockstep: record each run with `perf record -a` and report the CPU
#                       milliseconds per step of its world, agents and observer over its stepping
#                       phase, shoal beside the harness, into the table and lockstep/profile.md;
#                       needs perf and root; the profiler's own cost is in the steps/s of that run)
#
#   binn      shoal-bench-binn: BINN neuron updates/s, 70x70 and 17x17 maps, vs the scalar loop
#   controller  shoal-bench-controller: controllers' CPU per robot-step at N = 13 (double, float local maps)
#   sim       shoal-sim robot-steps/s at N = 13, 100, 1000 (and 4096), grid vs brute-force sensing
#   study     wall time of `shoal-study run` (30 moving cases x 5 methods, --jobs 2)
#   lockstep  distributed lock-step steps/s, shoal (launch-local.sh) vs the bare Fast DDS
#             harness (shoal-dds-harness, same sample sizes, QoS file, transports, discovery),
#             start-up time and PSS per agent process, at each N
#   realtime  largest N whose real-time run (dt 0.1 s) had no stale command
#   scaleout  (not run unless named; root) deploy/scaleout.sh: 8 simulated hosts x 64 agents and
#             two discovery servers (--quick: 4 x 16): start-up, steps/s, PSS per agent, UDP
#             datagrams per step per host (docs/scaleout.md)
#
# Scaled-up scenarios: the moving scenario's threat and a moving obstacle with N robots placed
# at random (about 20 m^2 per robot, as the paper's 13) in an arena grown to hold them.
# --quick: small N and few steps (for CI; figures are not comparable with a full run).
# Writes DIR/bench.json, DIR/bench.md (the table) and DIR/steps_vs_n.svg; prints the table.
# Every process it starts is stopped by PID on exit. Exit code: 0 when every section ran,
# 1 when one failed (its figures are missing from the table), 2 on bad arguments.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/lib/processes.sh"
source "$here/lib/scaled_scenario.sh"
usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die_usage() { echo "bench: $*" >&2; usage >&2; exit 2; }

qos=$SHOAL_SOURCE/deploy/qos/shoal.xml transport=udp quick=0 out="" sections="binn controller sim study lockstep realtime" ns="" rt_seconds="" rt_ns="" profile=0
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --quick) quick=1 ;;
    --out) out=${2:?--out needs a directory}; shift ;;
    --bin) SHOAL_BIN=${2:?--bin needs a directory}; shift ;;
    --sections) sections=${2//,/ }; shift ;;
    --transport) transport=${2:?--transport needs a name}; shift ;;
    --qos) qos=$(realpath "${2:?--qos needs a file}"); shift ;;
    --ns) ns=${2:?--ns needs numbers}; shift ;;
    --realtime-seconds) rt_seconds=${2:?}; shift ;;
    --realtime-ns) rt_ns=${2:?}; shift ;;
    --profile) profile=1 ;;
    *) die_usage "unknown argument $1" ;;
  esac
  shift
done
for s in $sections; do
  [[ " binn controller sim study lockstep realtime scaleout " == *" $s "* ]] || die_usage "unknown section $s"
done
for n in $ns $rt_ns; do [[ $n =~ ^[1-9][0-9]*$ ]] || die_usage "N must be a positive integer, not '$n'"; done
[[ -z $rt_seconds || $rt_seconds =~ ^[1-9][0-9]*$ ]] || die_usage "--realtime-seconds must be a positive integer"
((profile == 0)) || command -v perf > /dev/null || die_usage "--profile needs perf (Debian linux-perf)"
for b in shoal-bench-binn shoal-bench-controller shoal-sim shoal-study shoal-world shoal-agent shoal-observer shoal-dds-harness \
         shoal-bench-sizes; do
  [[ -x $SHOAL_BIN/$b ]] || die_usage "$SHOAL_BIN/$b not found (build with all tools, or give --bin)"
done
[[ " default udp shm " == *" $transport "* ]] || die_usage "--transport must be default, udp or shm"
[[ -f $qos ]] || die_usage "QoS file $qos does not exist"
command -v jq > /dev/null || die_usage "jq is required"
command -v python3 > /dev/null || die_usage "python3 is required"

if ((quick)); then
  ns=${ns:-"13 32"} rt_ns=${rt_ns:-"13"} rt_seconds=${rt_seconds:-5}
  sim_ns="13 100" study_cases=2 binn_min_time=0.05
else
  ns=${ns:-"13 32 64 128 256"} rt_ns=${rt_ns:-"32 64 128 256"} rt_seconds=${rt_seconds:-60}
  sim_ns="13 100 1000 4096" study_cases=30 binn_min_time=0.5
fi
out=${out:-$SHOAL_SOURCE/runs/bench-$(date +%Y%m%d-%H%M%S)-$$}
mkdir -p "$out" || exit 1
rows=$out/rows.jsonl
: > "$rows"
: > "$out/pids"
trap shoal_on_exit EXIT
shoal_alloc_domain domain || exit 1
failed=0

# row SECTION KEY VALUE UNIT [TARGET_TEXT MET(true/false/null)] [NOTE]
row() {
  jq -nc --arg s "$1" --arg k "$2" --arg v "$3" --arg u "$4" --arg t "${5:-}" --arg m "${6:-null}" --arg n "${7:-}" \
    '{section:$s, key:$k, value:($v|tonumber), unit:$u, target:$t, met:($m|fromjson), note:$n}' >> "$rows"
}
fail() { shoal_log "bench: $*"; failed=1; }
ge() { python3 -c "import sys; print('true' if float(sys.argv[1]) >= float(sys.argv[2]) else 'false')" "$1" "$2"; }
le() { python3 -c "import sys; print('true' if float(sys.argv[1]) <= float(sys.argv[2]) else 'false')" "$1" "$2"; }
calc() { python3 -c "import sys; print(eval(sys.argv[1]))" "$1"; }

# Mean PSS [kB] of the live processes among PIDS whose command line matches PATTERN. One awk
# process per call and bash builtins otherwise: at N = 256 a fork per PID every 2 s (tr, grep,
# awk) took about 15 % of the machine during the lock-step runs (bench.sh --profile showed it).
mean_pss_kb() {
  local pattern=$1 pid cmd arg files=()
  shift
  for pid in "$@"; do
    [[ -r /proc/$pid/smaps_rollup ]] || continue
    cmd="" arg=""
    { IFS= read -r -d '' cmd && IFS= read -r -d '' arg; } < "/proc/$pid/cmdline" 2> /dev/null
    [[ "$cmd ${arg:-}" == *"$pattern"* ]] || continue
    files+=("/proc/$pid/smaps_rollup")
  done
  ((${#files[@]})) || return 0
  awk '/^Pss:/ {total += $2; count++} END {if (count) print int(total / count)}' "${files[@]}" 2> /dev/null
}

# --- BINN kernel ---------------------------------------------------------------------------
bench_binn() {
  shoal_log "binn: shoal-bench-binn (min time $binn_min_time s per case)"
  "$SHOAL_BIN/shoal-bench-binn" --benchmark_format=json --benchmark_min_time="$binn_min_time" \
    > "$out/binn.json" 2> "$out/binn.log" || { fail "shoal-bench-binn failed (see $out/binn.log)"; return; }
  local size k s r q
  for size in 70 17; do
    # moving inputs: every cell computed, the kernel's own rate; settled: cells that cannot change are skipped
    k=$(jq -r ".benchmarks[] | select(.name == \"BM_KernelMoving/$size\") | .items_per_second" "$out/binn.json")
    s=$(jq -r ".benchmarks[] | select(.name == \"BM_ScalarMoving/$size\") | .items_per_second" "$out/binn.json")
    q=$(jq -r ".benchmarks[] | select(.name == \"BM_Kernel/$size\") | .items_per_second" "$out/binn.json")
    [[ -n $k && -n $s && -n $q ]] || { fail "binn: no result for $size x $size"; continue; }
    r=$(calc "$k / $s")
    row binn "binn_${size}_updates_per_s" "$k" "updates/s" ">= 1e9" "$(ge "$k" 1e9)" "${size}x${size} map, double, one core, inputs moving every control step"
    row binn "binn_${size}_scalar_updates_per_s" "$s" "updates/s" "" null "scalar reference loop, same inputs"
    row binn "binn_${size}_vs_scalar" "$r" "x" ">= 5" "$(ge "$r" 5)" "same binary, bit-identical results"
    row binn "binn_${size}_settled_updates_per_s" "$q" "updates/s" "" null \
      "settled map, inputs held: cells per second, unchanged cells skipped (maps over 1024 cells)"
  done
  # The kernel divides once per neuron: division alone bounds its rate and its gain over scalar.
  k=$(jq -r '.benchmarks[] | select(.name == "BM_DivisionVector/70") | .items_per_second' "$out/binn.json")
  s=$(jq -r '.benchmarks[] | select(.name == "BM_DivisionScalar/70") | .items_per_second' "$out/binn.json")
  [[ -n $k && -n $s ]] || { fail "binn: no division result"; return; }
  row binn binn_division_vector_per_s "$k" "divisions/s" "" null "division alone, kernel's vector width: the kernel's ceiling"
  row binn binn_division_scalar_per_s "$s" "divisions/s" "" null "division alone, scalar"
  row binn binn_division_vector_vs_scalar "$(calc "$k / $s")" "x" "" null "what vectors gain on the division"
}

# --- controllers alone ------------------------------------------------------------------
bench_controller() {
  local file=$out/scenarios/scaled-13-controller.yaml set json key
  mkdir -p "$out/scenarios"
  scaled_scenario 13 "$( ((quick)) && echo 10 || echo 50)" "$file"
  for set in "" binn.float_local_maps=true; do
    shoal_log "controller: shoal-bench-controller, scaled-13${set:+, $set}"
    json=$("$SHOAL_BIN/shoal-bench-controller" --scenario "$file" --repeat 3 ${set:+--set "$set"} 2> "$out/controller.log") \
      || { fail "shoal-bench-controller failed (see $out/controller.log)"; continue; }
    key=controller_13_ns_per_robot_step${set:+_float}
    row controller "$key" "$(jq .ns_per_robot_step <<< "$json")" "ns" "" null \
      "thread CPU per robot-step, replayed views${set:+, $set}; digest $(jq -r .digest <<< "$json")"
  done
}

# --- in-process runner -------------------------------------------------------------------
bench_sim() {
  local n t_max file mode flag rate
  for n in $sim_ns; do
    if ((quick)); then t_max=$((n <= 13 ? 20 : 5)); else
      case $n in 13) t_max=120 ;; 100) t_max=30 ;; 1000) t_max=10 ;; *) t_max=3 ;; esac
    fi
    file=$out/scenarios/scaled-$n-sim.yaml
    mkdir -p "$out/scenarios"
    scaled_scenario "$n" "$t_max" "$file"
    for mode in grid brute; do
      flag=()
      [[ $mode == brute ]] && flag=(--brute-force-sensing)
      shoal_log "sim: N=$n, $mode sensing, t_max $t_max s"
      if ! "$SHOAL_BIN/shoal-sim" --scenario "$file" --out "$out/sim/$n-$mode" --no-pictures "${flag[@]}" \
          --log-level warn > "$out/sim-$n-$mode.log" 2>&1; then
        fail "shoal-sim N=$n $mode failed (see $out/sim-$n-$mode.log)"
        continue
      fi
      rate=$(sed -n 's/.*(\([0-9.]*\) robot-steps\/s).*/\1/p' "$out/sim-$n-$mode.log")
      [[ -n $rate ]] || { fail "shoal-sim N=$n $mode printed no robot-steps/s"; continue; }
      row sim "sim_${n}_${mode}_robot_steps_per_s" "$rate" "robot-steps/s" "" null \
        "N=$n, $mode sensing, full algorithm, t_max $t_max s, files written; at large N most robots start beyond the danger radius"
    done
  done
}

bench_study() {
  local t0 t1 wall jobs=2
  shoal_log "study: shoal-study run, $study_cases moving cases x 5 methods, --jobs $jobs"
  t0=$(date +%s.%N)
  if ! "$SHOAL_BIN/shoal-study" --log-level warn run --family moving --cases "$study_cases" --methods all \
      --jobs "$jobs" --fresh --out "$out/study" > "$out/study.log" 2>&1; then
    fail "shoal-study run failed (see $out/study.log)"
    return
  fi
  t1=$(date +%s.%N)
  wall=$(calc "$t1 - $t0")
  if ((study_cases == 30)); then
    row study study_30x5_wall_s "$wall" "s" "< 30" "$(le "$wall" 30)" "30 moving cases x 5 methods, 2 jobs"
  else
    row study "study_${study_cases}x5_wall_s" "$wall" "s" "" null "$study_cases moving cases x 5 methods, 2 jobs (quick)"
  fi
}

# --- distributed lock-step ------------------------------------------------------------------
# spawned PID NAME: a harness process to stop on exit, listed in $out/pids (as launch-local's
# RUN/logs/pids, which are appended there too), so a test can check that none outlived the bench.
spawned() {
  pids+=("$1")
  shoal_track "$1"
  echo "$1 $2" >> "$out/pids"
}

# Polls the mean agent PSS while PID lives, every 0.1 s for the first 3 s and every 2 s after
# (a --quick run at N = 13 can end within 2 s of its start: twice in one CI run no poll saw an
# agent); prints the largest mean seen.
watch_pss() {  # PID PATTERN PIDFILE_OR_EMPTY PIDS...
  local watched=$1 pattern=$2 pidfile=$3 best=0 m pids polls=0
  shift 3
  while shoal_alive "$watched"; do
    if [[ -n $pidfile ]]; then pids=$(awk '{print $1}' "$pidfile" 2> /dev/null); else pids="$*"; fi
    # shellcheck disable=SC2086
    m=$(mean_pss_kb "$pattern" $pids)
    [[ -n $m ]] && ((m > best)) && best=$m
    if ((polls++ < 30)); then sleep 0.1; else sleep 2; fi
  done
  echo "$best"
}

steps_for() {  # N -> lock-step steps of a run
  if ((quick)); then echo 100; return; fi
  case $1 in 13|32) echo 1000 ;; 64) echo 500 ;; 128) echo 300 ;; *) echo 200 ;; esac
}

# profile_start DATA: starts recording the whole machine into DATA, with wall-clock time stamps
# so that profile_rows can keep the samples of the stepping phase only, and returns once perf
# records (its workload has begun). profile_stop ends it. Sets profile_pid.
profile_start() {
  local data=$1
  rm -f "$data.recording" "$data.done"
  perf record -q -a -k CLOCK_REALTIME -F "$profile_freq" -o "$data" -- bash -c \
    "touch '$data.recording'; for ((i = 0; i < 72000; i++)); do [[ -f '$data.done' ]] && exit 0; sleep 0.05; done" \
    > "$data.log" 2>&1 &
  profile_pid=$!
  shoal_track "$profile_pid"
  echo "$profile_pid perf-record" >> "$out/pids"
  local deadline=$((SECONDS + 20))
  until [[ -f $data.recording ]]; do
    shoal_alive "$profile_pid" && ((SECONDS < deadline)) || { fail "perf record did not start (see $data.log)"; return 1; }
    sleep 0.02
  done
}
profile_stop() {
  touch "$1.done"
  wait "$profile_pid"
}
profile_freq=999

# profile_rows WHO N DATA PIDFILE FROM_EPOCH SECONDS STEPS: table rows of CPU ms per step by
# role over [FROM, FROM + SECONDS], and the agents' and world's shared objects into profile.md.
profile_rows() {
  local who=$1 n=$2 data=$3 pidfile=$4 from=$5 wall=$6 steps=$7 json r
  [[ -s $data ]] || { fail "profile $who N=$n: no recording"; return; }
  json=$(python3 "$SHOAL_SOURCE/tools/bench/profile_classes.py" --data "$data" --pids "$pidfile" \
    --freq "$profile_freq" --from "$from" --seconds "$wall" --steps "$steps") || { fail "profile $who N=$n failed"; return; }
  for r in world agents observer; do
    row profile "profile_${n}_${who}_${r}_cpu_ms_per_step" "$(jq ".$r" <<< "$json")" "ms/step" "" null \
      "perf record -a over the $steps steps"
  done
  row profile "profile_${n}_${who}_idle_cpu_ms_per_step" "$(jq '.idle' <<< "$json")" "ms/step" "" null \
    "idle CPU; other processes: $(jq -r '.other * 1000 | round / 1000' <<< "$json") ms/step"
  {
    echo "### $who, N = $n ($steps steps in $(jq -r '.seconds * 1000 | round / 1000' <<< "$json") s, $(jq .samples <<< "$json") samples)"
    echo
    jq -r '"CPU ms per step: " + ([("world", "agents", "observer", "discovery", "other", "idle") as $r | "\($r) \(.[$r] * 1000 | round / 1000)"] | join(", "))' <<< "$json"
    echo
    echo "agents' samples by shared object: $(jq -r '[.agent_dsos[] | "\(.[0]) \(.[1] * 100 | round)%"] | join(", ")' <<< "$json")"
    echo
    echo "world's samples by shared object: $(jq -r '[.world_dsos[] | "\(.[0]) \(.[1] * 100 | round)%"] | join(", ")' <<< "$json")"
    echo
  } >> "$out/lockstep/profile.md"
}

shoal_lockstep() {  # N DIR SCENARIO -> sets s_rate s_steps s_start s_pss
  local n=$1 dir=$2 scenario=$3 lpid pss_file=$2.pss
  s_rate="" s_steps="" s_start="" s_pss=""
  ((profile)) && { profile_start "$dir.perf" || return 1; }
  "$here/launch-local.sh" "$scenario" --out "$dir" --domain "$domain" --log-level warn \
    --qos "$qos" --transport "$transport" --start-timeout 180 --step-timeout 10 > "$dir.log" 2>&1 &
  lpid=$!
  shoal_track "$lpid"
  until [[ -f $dir/logs/pids ]] || ! shoal_alive "$lpid"; do sleep 0.1; done
  shoal_track_pidfile "$dir/logs/pids"
  echo "$lpid launch-local" >> "$out/pids"
  watch_pss "$lpid" "shoal-agent" "$dir/logs/pids" > "$pss_file" &
  local wpid=$!
  wait "$lpid"
  local rc=$?
  wait "$wpid"
  ((profile)) && profile_stop "$dir.perf"
  cat "$dir/logs/pids" >> "$out/pids"
  if ((rc != 0)) || [[ ! -f $dir/world.json ]]; then
    fail "shoal lock-step N=$n failed (exit $rc, see $dir.log)"
    return 1
  fi
  s_steps=$(jq .steps "$dir/world.json")
  s_rate=$(jq .steps_per_s "$dir/world.json")
  local launch world wait
  launch=$(awk '$1 == "launch" {print $2}' "$dir/logs/times")
  world=$(awk '$1 == "world" {print $2}' "$dir/logs/times")
  wait=$(jq .start_wait_s "$dir/world.json")
  s_start=$(calc "$world - $launch + $wait")
  s_pss=$(cat "$pss_file")
  ((profile)) && profile_rows shoal "$n" "$dir.perf" "$dir/logs/pids" "$(jq .stepping_began_epoch_s "$dir/world.json")" \
    "$(jq .run_wall_s "$dir/world.json")" "$s_steps"
  return 0
}

harness_lockstep() {  # N STEPS DIR VIEW CMD STATE -> sets h_rate h_start h_pss
  local n=$1 steps=$2 dir=$3 view=$4 cmd=$5 state=$6
  h_rate="" h_start="" h_pss=""
  mkdir -p "$dir"
  local qos=$qos ds=0 next_id=0 ids_on=0 pids=() pid
  ((n > 48)) && ds=1  # what launch-local.sh does
  ((profile)) && { profile_start "$dir.perf" || return 1; }
  local launch
  launch=$(date +%s.%N)
  if ((ds)); then
    local port=$((7000 + domain))
    "$here/hosts/make-profile.sh" server "$dir/qos-discovery-server.xml" --server "127.0.0.1:$port" --base "$qos" \
      > /dev/null || { ((profile)) && profile_stop "$dir.perf"; return 1; }
    qos=$dir/qos-discovery-server.xml
    (exec -a shoal-discovery-server fast-discovery-server -i 0 -l 127.0.0.1 -p "$port") > "$dir/discovery-server.log" 2>&1 &
    spawned $! discovery-server
    ids_on=1
  fi
  local common=(--domain "$domain" --qos "$qos" --transport "$transport")
  # Sets pid_arg to the next process's --participant-id (as launch-local.sh: observer 0, world 1, agents 2..).
  local pid_arg=()
  next_pid_arg() {
    pid_arg=()
    ((ids_on)) && pid_arg=(--participant-id "$next_id")
    next_id=$((next_id + 1))
  }
  next_pid_arg
  "$SHOAL_BIN/shoal-dds-harness" observer "${common[@]}" "${pid_arg[@]}" > "$dir/observer.log" 2>&1 &
  spawned $! harness-observer
  next_pid_arg
  local world_id=("${pid_arg[@]}")
  local i
  for ((i = 1; i <= n; i++)); do
    if ((i > 1 && (i - 1) % 32 == 0)); then sleep 1; fi  # waves, as launch-local.sh
    next_pid_arg
    "$SHOAL_BIN/shoal-dds-harness" agent --id "$i" --cmd-bytes "$cmd" "${common[@]}" "${pid_arg[@]}" \
      > "$dir/agent-$i.log" 2>&1 &
    spawned $! "harness-agent-$i"
  done
  "$SHOAL_BIN/shoal-dds-harness" --log-level info world --agents "$n" --steps "$steps" --view-bytes "$view" \
    --state-bytes "$state" --start-timeout 180 --step-timeout 10 "${common[@]}" "${world_id[@]}" --out "$dir/world.json" \
    > "$dir/world.log" 2>&1 &
  local wpid=$!
  spawned "$wpid" harness-world
  watch_pss "$wpid" "shoal-dds-harness agent" "" "${pids[@]}" > "$dir/pss" &
  local mpid=$!
  wait "$wpid"
  local rc=$?
  wait "$mpid"
  ((profile)) && profile_stop "$dir.perf"
  # Agents and observer end on the end marker; give them 10 s, then stop them.
  local deadline=$((SECONDS + 10))
  for pid in "${pids[@]:$ds}"; do
    while shoal_alive "$pid" && ((SECONDS < deadline)); do sleep 0.1; done
  done
  shoal_stop_pids 5 "${pids[@]}"
  if ((rc != 0)) || [[ ! -f $dir/world.json ]]; then
    fail "harness lock-step N=$n failed (exit $rc, see $dir/world.log)"
    return 1
  fi
  h_rate=$(jq .steps_per_s "$dir/world.json")
  h_start=$(calc "$(jq .ready_epoch_s "$dir/world.json") - $launch")
  h_pss=$(cat "$dir/pss")
  ((profile)) && profile_rows harness "$n" "$dir.perf" "$out/pids" "$(jq .ready_epoch_s "$dir/world.json")" \
    "$(jq .run_wall_s "$dir/world.json")" "$(jq .steps "$dir/world.json")"
  return 0
}

bench_lockstep() {
  local n steps scenario sizes view cmd state ratio
  mkdir -p "$out/lockstep" "$out/scenarios"
  for n in $ns; do
    steps=$(steps_for "$n")
    scenario=$out/scenarios/scaled-$n-lockstep.yaml
    scaled_scenario "$n" "$(calc "$steps * 0.1")" "$scenario"
    shoal_log "lockstep: N=$n, up to $steps steps: shoal"
    shoal_lockstep "$n" "$out/lockstep/shoal-$n" "$scenario" || continue
    row lockstep "lockstep_${n}_shoal_steps_per_s" "$s_rate" "steps/s" "$( ((n == 13)) && echo ">= 1000")" \
      "$( ((n == 13)) && ge "$s_rate" 1000 || echo null)" "N=$n agent processes, $s_steps steps"
    row lockstep "lockstep_${n}_shoal_startup_s" "$s_start" "s" "$( ((n == 256)) && echo "< 30")" \
      "$( ((n == 256)) && le "$s_start" 30 || echo null)" "first process launched -> every agent matched"
    if [[ -n $s_pss && $s_pss != 0 ]]; then
      row lockstep "lockstep_${n}_shoal_pss_per_agent_mb" "$(calc "$s_pss / 1024")" "MB" \
        "$( ((n == 256)) && echo "< 5")" "$( ((n == 256)) && le "$(calc "$s_pss / 1024")" 5 || echo null)" \
        "largest mean over the run"
    fi
    # The harness runs as many steps as shoal did, with shoal's mean sample sizes of that run.
    sizes=$("$SHOAL_BIN/shoal-bench-sizes" --scenario "$scenario" --max-steps "$s_steps") \
      || { fail "shoal-bench-sizes N=$n failed"; continue; }
    view=$(jq .view_bytes <<< "$sizes") cmd=$(jq .cmd_bytes <<< "$sizes") state=$(jq .state_bytes <<< "$sizes")
    shoal_log "lockstep: N=$n, $s_steps steps: bare harness (view $view B, cmd $cmd B, state $state B)"
    harness_lockstep "$n" "$s_steps" "$out/lockstep/harness-$n" "$view" "$cmd" "$state" || continue
    ratio=$(calc "$s_rate / $h_rate")
    row lockstep "lockstep_${n}_harness_steps_per_s" "$h_rate" "steps/s" "" null "bare Fast DDS harness, same run"
    row lockstep "lockstep_${n}_shoal_vs_harness" "$ratio" "x" ">= 0.9" "$(ge "$ratio" 0.9)" ""
    row lockstep "lockstep_${n}_harness_startup_s" "$h_start" "s" "" null ""
    [[ -n $h_pss && $h_pss != 0 ]] && row lockstep "lockstep_${n}_harness_pss_per_agent_mb" "$(calc "$h_pss / 1024")" "MB" "" null ""
  done
}

# --- real time ------------------------------------------------------------------------------
bench_realtime() {
  local n scenario dir best=0 stale missing
  mkdir -p "$out/realtime"
  for n in $rt_ns; do
    scenario=$out/scenarios/scaled-$n-realtime.yaml
    mkdir -p "$out/scenarios"
    # No early end: the run lasts rt_seconds of simulated (= wall) time.
    scaled_scenario "$n" "$rt_seconds" "$scenario" --end-after-escape 100000
    dir=$out/realtime/shoal-$n
    shoal_log "realtime: N=$n for $rt_seconds s"
    "$here/launch-local.sh" "$scenario" --realtime --out "$dir" --domain "$domain" --log-level warn \
      --qos "$qos" --transport "$transport" --start-timeout 180 > "$dir.log" 2>&1 &
    local lpid=$!
    shoal_track "$lpid"
    until [[ -f $dir/logs/pids ]] || ! shoal_alive "$lpid"; do sleep 0.1; done
    shoal_track_pidfile "$dir/logs/pids"
    wait "$lpid"
    echo "$lpid launch-local" >> "$out/pids"
    cat "$dir/logs/pids" >> "$out/pids"
    if [[ ! -f $dir/world.json ]]; then fail "realtime N=$n: no world.json (see $dir.log)"; break; fi
    stale=$(jq .stale_commands "$dir/world.json") missing=$(jq .missing_commands "$dir/world.json")
    row realtime "realtime_${n}_stale_commands" "$stale" "commands" "" null \
      "N=$n, $rt_seconds s at dt 0.1 s, $missing missing"
    if ((stale == 0 && missing == 0)); then best=$n; else break; fi
  done
  if ((best > 0)); then
    local target=">= 128" met
    met=$(ge "$best" 128)
    ((quick)) && target="" met=null  # quick mode tries N = 13 only
    row realtime realtime_max_n "$best" "robots" "$target" "$met" \
      "largest N tried ($rt_ns) with no stale or missing command over $rt_seconds s"
  else
    fail "realtime: no N without stale commands among $rt_ns"
  fi
}

# --- scaled out on simulated hosts ---------------------------------------------------------
bench_scaleout() {
  local hosts=8 per_host=64 dir=$out/scaleout r n
  ((quick)) && hosts=4 per_host=16
  n=$((hosts * per_host))
  ((EUID == 0)) || { fail "scaleout needs root (network namespaces)"; return; }
  shoal_log "scaleout: $hosts simulated hosts x $per_host agents, two discovery servers"
  "$here/scaleout.sh" --hosts "$hosts" --agents-per-host "$per_host" --steps 50 --servers 2 --bin "$SHOAL_BIN" \
    --out "$dir" > "$dir.log" 2>&1 || { fail "scaleout failed (see $dir.log)"; return; }
  r=$dir/scaleout.json
  local note="$hosts network namespaces x $per_host agents + world/observer/server 0 + server 1, UDPv4, multicast off"
  row scaleout "scaleout_${n}_startup_s" "$(jq .startup_s "$r")" "s" "" null "first launch -> stepping; $note"
  row scaleout "scaleout_${n}_steps_per_s" "$(jq .steps_per_s "$r")" "steps/s" "" null "$(jq .steps "$r") steps"
  row scaleout "scaleout_${n}_pss_per_agent_mb" "$(jq .pss.agent.per_process_mb "$r")" "MB" "" null \
    "$(jq .pss.agent.count "$r") agents sampled"
  row scaleout "scaleout_${n}_agent_host_datagrams_per_step" \
    "$(jq '[.hosts[] | select(.agents > 0) | .udp_in_per_step + .udp_out_per_step] | add / length' "$r")" \
    "datagrams/step" "" null "UDP in + out, mean over the agent hosts ($per_host agents each)"
  row scaleout "scaleout_${n}_world_host_datagrams_per_step" "$(jq '.hosts.h0 | .udp_in_per_step + .udp_out_per_step' "$r")" \
    "datagrams/step" "" null "UDP in + out of the world, observer and server 0"
}

began=$SECONDS
for s in $sections; do "bench_$s"; done
shoal_log "bench took $((SECONDS - began)) s"

machine=$(printf '%s, %s cores, %s MB RAM' "$(lscpu | sed -n 's/^Model name: *//p')" "$(nproc)" \
  "$(free -m | awk '/^Mem:/ {print $2}')")
python3 "$SHOAL_SOURCE/tools/bench/bench_report.py" --rows "$rows" --machine "$machine" --quick "$quick" \
  --json "$out/bench.json" --table "$out/bench.md" --svg "$out/steps_vs_n.svg" || exit 1
cat "$out/bench.md"
echo
echo "bench: $out/bench.json, $out/bench.md, $out/steps_vs_n.svg"
exit $failed
