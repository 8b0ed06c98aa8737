#!/usr/bin/env bash
# shoal-sim --help prints its options and exits 0; no arguments exits 2.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/sim_lib.sh"
core_setup core_sim_help

"$SHOAL_BIN/shoal-sim" --help >"$WORK/help.txt" 2>&1 || shoal_fail "--help exited with $?"
for opt in --scenario --params --set --method --out --log-level; do
  grep -q -- "$opt" "$WORK/help.txt" || shoal_fail "--help does not mention $opt"
done
shoal_pass "--help lists --scenario --params --set --method --out --log-level"

core_expect_exit2 "no arguments" "scenario"
