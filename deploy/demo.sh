#!/usr/bin/env bash
# One command from a fresh machine to the default scenario: installs what is
# missing, builds, and runs the static-obstacle scenario with 13 agent
# processes, a world and an observer talking over DDS. Prints a one-screen
# summary and where the run directory is.
#   deploy/demo.sh [RUN_DIR] [launch-local.sh options...]
# --help (or -h) as the first argument prints this text and does nothing else.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 0
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# Only what the demo runs: its packages, and the three programs (no tests,
# benchmarks or rigs) in a build tree of their own. deploy/test.sh installs
# and builds everything.
"$root/deploy/install-deps.sh" --demo
build=${SHOAL_BUILD_DIR:-$root/build-demo}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSHOAL_BUILD_TESTS=OFF -DSHOAL_BUILD_BENCHMARKS=OFF \
  -DSHOAL_RIGS= -DSHOAL_TOOLS= > /dev/null
cmake --build "$build" -j"$(nproc)" --target shoal-world shoal-agent shoal-observer
export SHOAL_BIN=$build/bin
out=$root/runs/demo-$(date +%Y%m%d-%H%M%S)
if [[ $# -gt 0 && $1 != -* ]]; then out=$1; shift; fi
rc=0
# launch-local logs progress on stderr and ends with the run's one-screen
# summary on stdout (the lines shoal-sim prints, from summary.json).
"$root/deploy/launch-local.sh" "$root/deploy/scenarios/static.yaml" --out "$out" "$@" || rc=$?
if [[ -f $out/summary.json ]]; then
  echo "  (in it: trajectory.svg, replay.html, trajectories.csv, events.csv, logs/)"
fi
exit "$rc"
