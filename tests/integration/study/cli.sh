#!/usr/bin/env bash
# shoal-study: --help for every subcommand, exit code 2 and a clear message on bad input.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/study_lib.sh"
study_setup study_cli
S=$SHOAL_BIN/shoal-study

for sub in "" cases run calibrate paper; do
  # shellcheck disable=SC2086
  $S $sub --help >"$WORK/help.txt" || shoal_fail "shoal-study $sub --help exited with $?"
  grep -q "Usage" "$WORK/help.txt" || shoal_fail "shoal-study $sub --help prints no usage"
done
grep -q -- "--jobs" <(grep . "$WORK/help.txt") || shoal_fail "paper --help does not mention --jobs"
shoal_pass "--help of every subcommand"

expect2() {
  local what=$1 pattern=$2
  shift 2
  local rc=0
  "$S" "$@" >"$WORK/out.txt" 2>"$WORK/err.txt" || rc=$?
  [[ $rc -eq 2 ]] || { cat "$WORK/err.txt" >&2; shoal_fail "$what: exit code $rc, expected 2"; }
  grep -Eq -- "$pattern" "$WORK/err.txt" || { cat "$WORK/err.txt" >&2; shoal_fail "$what: stderr does not match /$pattern/"; }
  shoal_pass "$what: exit 2, $(head -n1 "$WORK/err.txt")"
}
expect2 "no subcommand" "subcommand"
expect2 "unknown family" "family 'nowhere' is not one of" run --family nowhere --out "$WORK/s"
expect2 "unknown method" "method 'bogus' is not one of" run --methods shoal,bogus --out "$WORK/s"
expect2 "unknown parameter" "binn.nope: unknown parameter" run --set binn.nope=1 --out "$WORK/s"
expect2 "value out of range" "binn.A=-1: binn.A: -1 is outside" run --set binn.A=-1 --out "$WORK/s"
expect2 "malformed --set" "expected key=value" run --set binn.A --out "$WORK/s"
expect2 "missing --out" "--out is required" run --family moving
expect2 "zero cases" "--cases" run --cases 0 --out "$WORK/s"
expect2 "missing params file" "--params" paper --params "$WORK/none.yaml" --out "$WORK/p"
expect2 "too many paper cases" "--cases" paper --cases 101 --out "$WORK/p"
[[ ! -e $WORK/s && ! -e $WORK/p ]] || shoal_fail "a rejected command left a study directory behind"
shoal_pass "bad inputs are refused before anything is written"
