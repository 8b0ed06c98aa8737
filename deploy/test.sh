#!/usr/bin/env bash
# One command from a fresh machine to a passing test suite: installs what is
# missing, builds, and runs every unit and integration test through CTest.
# Unit tests run in parallel; integration tests (many processes each, DDS
# discovery, timeouts) run one at a time so that they do not starve each
# other of CPU on a small machine.
#   deploy/test.sh [CTEST_ARGS...]
# --help (or -h) as the first argument prints this text and does nothing else.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 0
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
cd "${SHOAL_BUILD_DIR:-$root/build}"
rc=0
ctest --output-on-failure -L unit -j"$(nproc)" "$@" || rc=$?
ctest --output-on-failure -LE unit -j"${SHOAL_TEST_JOBS:-1}" "$@" || rc=$?
exit "$rc"
