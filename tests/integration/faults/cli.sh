#!/usr/bin/env bash
# Every executable (each shoal-* program in bin/ and deploy/launch-local.sh)
# rejects an unknown flag, and each one with required options
# rejects their absence, with exit code 2, a message naming the problem and a
# usage line ("Usage: NAME ..." or, for the scripts, their synopsis line).
# Required options are read from each program's --help (CLI11 marks them
# REQUIRED) and filled with values of their type for the unknown-flag case.
# deploy/demo.sh is not run: it installs and builds first, then hands its
# flags to launch-local.sh, which is checked here. Every deploy script's
# --help is: exit 0, its text, nothing else done.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
trap shoal_on_exit EXIT
dir=$(shoal_test_dir faults-cli)
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml

failures=()
fail_case() { failures+=("$1"); shoal_log "  FAILED $1"; }

# CASE NAME USAGE-REGEX MUST-MENTION CMD...: exit 2, the mention, a usage line
expect_usage_error() {
  local case=$1 name=$2 usage_re=$3 mention=$4
  shift 4
  local log=$dir/$case.log rc
  timeout 30 "$@" > "$log" 2>&1 < /dev/null
  rc=$?
  if ((rc != 2)); then
    fail_case "$case: exit $rc, expected 2: $(head -c 300 "$log")"
  elif ! grep -qF -- "$mention" "$log"; then
    fail_case "$case: the message does not name '$mention': $(head -c 300 "$log")"
  elif ! grep -Eq -- "$usage_re" "$log"; then
    fail_case "$case: no usage line: $(head -c 300 "$log")"
  fi
}

# A value of the type CLI11 prints in --help (TEXT:FILE, INT, FLOAT:..., TEXT:{a,b}).
value_for() {
  case $1 in
    *FILE*) echo "$scenario" ;;
    *DIR*) echo "$dir" ;;
    *\{*) sed -E 's/.*\{([^,}]*).*/\1/' <<< "$1" ;;
    INT* | UINT* | FLOAT*) echo 1 ;;
    *) echo "$dir/value" ;;
  esac
}

programs=()
for exe in "$SHOAL_BIN"/shoal-*; do
  [[ -x $exe && -f $exe ]] && programs+=("$exe")
done
((${#programs[@]} >= 5)) || shoal_fail "only ${#programs[@]} programs in $SHOAL_BIN"

for exe in "${programs[@]}"; do
  name=$(basename "$exe")
  usage_re="^Usage: $name( |$)"
  help=$(timeout 30 "$exe" --help 2>&1) || { fail_case "$name --help failed"; continue; }
  required=() filled=()
  while read -r opt type; do
    required+=("$opt")
    filled+=("$opt" "$(value_for "$type")")
  done < <(grep -E '^\s+--[a-z-]+ [^ ]+ .*REQUIRED' <<< "$help" | sed -E 's/^\s+(--[a-z-]+) ([^ ]+).*/\1 \2/')
  # shoal-agent needs --id unless it only prints its parameters (checked after parsing).
  [[ $name == shoal-agent ]] && { required+=(--id); filled+=(--id 1); }
  expect_usage_error "$name-unknown" "$name" "$usage_re" "--no-such-flag" \
    "$exe" "${filled[@]}" --domain "$domain" --no-such-flag
  if ((${#required[@]})); then
    expect_usage_error "$name-missing" "$name" "$usage_re" "${required[0]}" "$exe" --domain "$domain"
  fi
  shoal_log "$name: unknown flag$( ((${#required[@]})) && echo " and missing ${required[*]}") checked"
done

launch=$SHOAL_SOURCE/deploy/launch-local.sh
script_re='^\s*(Usage: )?\S*launch-local(\.sh)? .*\['
expect_usage_error launch-unknown launch-local "$script_re" "--no-such-flag" "$launch" "$scenario" --no-such-flag
expect_usage_error launch-missing launch-local "$script_re" "no scenario" "$launch" --out "$dir/none"
# Every deploy script answers --help with its text and exit 0, and does nothing
# else (build.sh, test.sh and demo.sh would otherwise start building).
scripts=0
for script in "$SHOAL_SOURCE"/deploy/*.sh "$SHOAL_SOURCE"/deploy/*/*.sh; do
  [[ $script == */deploy/lib/* ]] && continue
  rel=${script#"$SHOAL_SOURCE"/}
  log=$dir/help-$(basename "$script").log
  timeout 10 bash "$script" --help > "$log" 2>&1 < /dev/null
  rc=$?
  if ((rc != 0)); then
    fail_case "$rel --help: exit $rc, expected 0: $(head -c 300 "$log")"
  elif (($(wc -l < "$log") < 2)); then
    fail_case "$rel --help printed no help: $(head -c 300 "$log")"
  fi
  scripts=$((scripts + 1))
done
((scripts >= 10)) || fail_case "only $scripts deploy scripts found"
shoal_log "$scripts deploy scripts: --help checked"
# A bad SHOAL_TEST_ATTEMPTS is refused before test.sh installs or builds anything.
log=$dir/test-attempts.log
SHOAL_TEST_ATTEMPTS=x SHOAL_BUILD_DIR=$dir/no-build timeout 10 bash "$SHOAL_SOURCE/deploy/test.sh" > "$log" 2>&1 < /dev/null
rc=$?
if ((rc != 2)) || ! grep -q 'SHOAL_TEST_ATTEMPTS=x: expected 1 to 9' "$log" || [[ -e $dir/no-build ]]; then
  fail_case "deploy/test.sh with SHOAL_TEST_ATTEMPTS=x: exit $rc, expected 2 and its message: $(head -c 300 "$log")"
fi
shoal_assert_no_leftovers "$domain"

if ((${#failures[@]})); then
  shoal_fail "${#failures[@]} command lines not rejected properly:$(printf '\n  %s' "${failures[@]}")"
fi
shoal_pass "${#programs[@]} programs and launch-local.sh reject unknown flags and missing required options (usage, exit 2); $scripts deploy scripts answer --help"
