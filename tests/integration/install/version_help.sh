#!/usr/bin/env bash
# README.md states the project version of CMakeLists.txt near its top, and
# every built shoal executable answers --version with "NAME VERSION" (that
# version, plus "(git DESCRIBE)" from a git tree),
# --help with a usage line naming the program (never the path it was run by),
# both with exit 0, and a bad option with that usage line and exit 2; each
# subcommand (shoal-study run, ...) the same with "Usage: PROGRAM SUBCOMMAND".
set -uo pipefail
source "$(dirname "$0")/../lib.sh"

version=$(sed -n 's/^project(shoal VERSION \([0-9.]*\).*/\1/p' "$SHOAL_SOURCE/CMakeLists.txt")
[[ -n $version ]] || shoal_fail "no project(shoal VERSION ...) in $SHOAL_SOURCE/CMakeLists.txt"
# README.md names the same version near its top ("shoal 0.1.0 ...").
readme_version=$(head -n 5 "$SHOAL_SOURCE/README.md" | sed -n 's/^shoal \([0-9][0-9.]*\)\b.*/\1/p')
[[ $readme_version == "$version" ]] ||
  shoal_fail "README.md's first lines name version '${readme_version}', CMakeLists.txt $version"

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
checked_subs=()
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

  # CLI11 lists subcommands under "Subcommands:", one "  NAME  what it does" per line.
  subs=$("$exe" --help 2>&1 | sed -n '/^Subcommands:/,/^$/{s/^  \([a-z][a-z0-9-]*\) .*/\1/p}')
  for sub in $subs; do
    out=$("$exe" "$sub" --help 2>&1)
    rc=$?
    ((rc == 0)) || bad "$name $sub --help exited $rc"
    grep -q "^Usage: $name $sub\( \|\$\)" <<<"$out" || bad "$name $sub --help has no line 'Usage: $name $sub ...'"
    out=$("$exe" "$sub" --no-such-option 2>&1)
    rc=$?
    ((rc == 2)) || bad "$name $sub --no-such-option exited $rc, want 2"
    grep -q "^Usage: $name $sub\( \|\$\)" <<<"$out" || bad "$name $sub --no-such-option prints no 'Usage: $name $sub ...'"
    checked_subs+=("$name $sub")
  done
done
((failures == 0)) || shoal_fail "$failures check(s) failed over ${#programs[@]} programs"
shoal_pass "--version, --help and a bad option of ${#programs[@]} programs: ${programs[*]}"
((${#checked_subs[@]} >= 4)) || shoal_fail "only ${#checked_subs[@]} subcommands found (shoal-study has run, paper, generalize, calibrate)"
shoal_pass "--help and a bad option of ${#checked_subs[@]} subcommands: $(IFS=,; echo "${checked_subs[*]}")"
