#!/usr/bin/env bash
# Every built shoal executable answers --version with "NAME VERSION" (the
# project version of CMakeLists.txt, plus "(git DESCRIBE)" from a git tree),
# --help with a usage line naming the program (never the path it was run by),
# both with exit 0, and a bad option with that usage line and exit 2.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"

version=$(sed -n 's/^project(shoal VERSION \([0-9.]*\).*/\1/p' "$SHOAL_SOURCE/CMakeLists.txt")
[[ -n $version ]] || shoal_fail "no project(shoal VERSION ...) in $SHOAL_SOURCE/CMakeLists.txt"

# The user's programs must be there; every other shoal-* program built (rigs,
# benchmarks) is checked too. The libFuzzer executables are not: libFuzzer owns
# their command line.
required=(shoal-sim shoal-study shoal-plot shoal-binn shoal-agent shoal-world shoal-observer)
shoal_require_bins "${required[@]}"
programs=()
for exe in "$SHOAL_BIN"/shoal-*; do
  name=$(basename "$exe")
  [[ -x $exe && -f $exe ]] || continue
  [[ $name =~ ^shoal-fuzz-(controller|scenario|params)$ ]] && continue
  programs+=("$name")
done
((${#programs[@]} >= ${#required[@]})) || shoal_fail "only ${#programs[@]} programs in $SHOAL_BIN"

failures=0
bad() { shoal_log "FAIL: $*"; failures=$((failures + 1)); }
for name in "${programs[@]}"; do
  exe=$SHOAL_BIN/$name
  out=$("$exe" --version 2>&1)
  rc=$?
  ((rc == 0)) || bad "$name --version exited $rc"
  [[ $out =~ ^$name\ ${version//./\\.}(\ \(git\ [^\)]+\))?$ ]] || bad "$name --version printed '$out', want '$name $version [(git ...)]'"

  out=$("$exe" --help 2>&1)
  rc=$?
  ((rc == 0)) || bad "$name --help exited $rc"
  grep -q "^Usage: $name\( \|\$\)" <<<"$out" || bad "$name --help has no line 'Usage: $name ...'"
  grep -qF "$SHOAL_BIN/" <<<"$out" && bad "$name --help names its path $SHOAL_BIN/"

  out=$("$exe" --no-such-option 2>&1)
  rc=$?
  ((rc == 2)) || bad "$name --no-such-option exited $rc, want 2"
  grep -q "^Usage: $name\( \|\$\)" <<<"$out" || bad "$name --no-such-option prints no 'Usage: $name ...'"
  # (Google Benchmark's own error line names argv[0]; the usage line must not.)
  grep "^Usage:" <<<"$out" | grep -qF "$SHOAL_BIN/" && bad "$name --no-such-option's usage names its path $SHOAL_BIN/"
done
((failures == 0)) || shoal_fail "$failures check(s) failed over ${#programs[@]} programs"
shoal_pass "--version, --help and a bad option of ${#programs[@]} programs: ${programs[*]}"
