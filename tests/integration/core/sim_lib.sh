# Helpers of the core (shoal-sim) integration tests. Source it after lib.sh.
#
#   core_setup NAME             sets WORK to a fresh directory, removed on exit
#   core_json_field FILE KEY    the raw JSON value of a top-level key of summary.json
#   core_expect_exit2 WHAT PATTERN ARGS...
#                               runs shoal-sim ARGS, expects exit code 2 and a
#                               stderr line matching the extended regex PATTERN

core_setup() {
  shoal_require_bins shoal-sim
  WORK=$(shoal_test_dir "$1")
  trap 'rc=$?; rm -rf "$WORK"; exit $rc' EXIT
}

core_json_field() {
  # summary.json is written with one key per line ("key": value,)
  sed -n "s/^  \"$2\": \(.*\)$/\1/p" "$1" | sed 's/,$//' | head -n1
}

core_expect_exit2() {
  local what=$1 pattern=$2
  shift 2
  local rc=0
  "$SHOAL_BIN/shoal-sim" "$@" >"$WORK/out.txt" 2>"$WORK/err.txt" || rc=$?
  if [[ $rc -ne 2 ]]; then
    cat "$WORK/err.txt" >&2
    shoal_fail "$what: exit code $rc, expected 2"
  fi
  if ! grep -Eq -- "$pattern" "$WORK/err.txt"; then
    cat "$WORK/err.txt" >&2
    shoal_fail "$what: stderr does not match /$pattern/"
  fi
  shoal_pass "$what: exit 2, $(head -n1 "$WORK/err.txt")"
}

# Runs one of the paper's scenarios and checks the summary: success, no
# collision, no member lost, an escape time.
core_scenario_succeeds() {
  local name=$1
  local file=$SHOAL_SOURCE/deploy/scenarios/$name.yaml
  [[ -f $file ]] || shoal_fail "$file is missing (one of the paper's three scenarios)"
  local rc=0
  "$SHOAL_BIN/shoal-sim" --scenario "$file" --out "$WORK/run" --log-level warn >"$WORK/out.txt" 2>&1 || rc=$?
  cat "$WORK/out.txt" >&2
  [[ $rc -eq 0 ]] || shoal_fail "shoal-sim exited with $rc on $name"
  local s=$WORK/run/summary.json
  [[ -f $s ]] || shoal_fail "no summary.json"
  local success collisions lost escape
  success=$(core_json_field "$s" success)
  collisions=$(core_json_field "$s" collisions)
  lost=$(core_json_field "$s" lost_members)
  escape=$(core_json_field "$s" escape_time_s)
  [[ $collisions == 0 ]] || shoal_fail "$name: $collisions collisions"
  [[ $lost == 0 ]] || shoal_fail "$name: $lost members lost"
  [[ -n $escape && $escape != null ]] || shoal_fail "$name: never escaped"
  [[ $success == true ]] || shoal_fail "$name: success is $success"
  shoal_pass "$name: success, escape time $escape s, no collision, no member lost"
}
