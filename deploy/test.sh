#!/usr/bin/env bash
# One command from a fresh machine to a passing test suite: installs what is
# missing, builds, and runs every unit and integration test through CTest.
# Unit tests run in parallel; integration tests (many processes each, DDS
# discovery, timeouts) run one at a time so that they do not starve each
# other of CPU on a small machine.
# An integration test that fails is run once more (SHOAL_TEST_ATTEMPTS, 2 by
# default; 1: no second attempt): a few fail now and then inside Fast DDS
# 2.9.1 (docs/testing.md lists them). Both attempts' output stays in the log,
# and the end of the run names every test that passed only on its second
# attempt. Unit tests get one attempt.
#   deploy/test.sh [CTEST_ARGS...]
# --help (or -h) as the first argument prints this text and does nothing else.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 0
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# (checked before the install and the build, which take minutes)
attempts=${SHOAL_TEST_ATTEMPTS:-2}
[[ $attempts =~ ^[1-9]$ ]] || { echo "SHOAL_TEST_ATTEMPTS=$attempts: expected 1 to 9" >&2; exit 2; }
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
cd "${SHOAL_BUILD_DIR:-$root/build}"
rc=0
ctest --output-on-failure -L unit -j"$(nproc)" "$@" || rc=$?
log=$(mktemp)
trap 'rm -f "$log"' EXIT
ctest --output-on-failure -LE unit -j"${SHOAL_TEST_JOBS:-1}" --repeat until-pass:"$attempts" "$@" 2>&1 |
  tee "$log" || rc=$?
# CTest prints "Test #N: NAME ...***Failed" for a failed attempt, then runs it again.
again=$({ grep -oP 'Test +#[0-9]+: \K\S+(?= \.+\*\*\*(Failed|Timeout|Exception))' "$log" || true; } | sort -u |
  while read -r name; do
    if grep -qP "Test +#[0-9]+: $name \.+ +Passed" "$log"; then echo "$name"; fi
  done)
if [[ -n $again ]]; then
  echo "passed only on a second attempt (each first attempt's output is above):"
  sed 's/^/  /' <<< "$again"
fi
exit "$rc"
