# Shared by the bench tests (sourced after lib.sh): run deploy/bench.sh and
# check that it left nothing running.

# run_bench OUT ARGS...: deploy/bench.sh ARGS --bin $SHOAL_BIN --out OUT, tracked so
# the test's exit trap stops it; stdout in OUT.stdout, stderr in OUT.stderr; the
# test fails (with the end of stderr) unless it exits 0.
run_bench() {
  local out=$1 pid rc
  shift
  "$SHOAL_SOURCE/deploy/bench.sh" "$@" --bin "$SHOAL_BIN" --out "$out" > "$out.stdout" 2> "$out.stderr" &
  pid=$!
  shoal_track "$pid"
  wait "$pid"
  rc=$?
  ((rc == 0)) || { tail -30 "$out.stderr" >&2; shoal_fail "bench.sh $* exited $rc"; }
}

# assert_bench_left_nothing OUT: no process bench.sh listed in OUT/pids still runs.
assert_bench_left_nothing() {
  local pid name left=""
  while read -r pid name; do
    [[ $pid =~ ^[0-9]+$ ]] && shoal_alive "$pid" && left+=" $pid($name)"
  done < "$1/pids"
  [[ -z $left ]] || shoal_fail "still running after bench.sh:$left"
}
