#!/usr/bin/env bash
# run.mcap (shoal-plot --mcap) read by the MCAP reference reader from the npm
# registry (@mcap/core), every CDR message decoded with its ros2msg schema by
# Foxglove's ROS 2 decoder, and compared with the run directory's CSV/JSON
# (mcap_reader/check_run_mcap.cjs). Negative controls (a flipped payload byte,
# a truncated file, a changed trajectory value, a QoS profile that is not the
# one the channels claim) prove the checks can fail.
#
# The npm packages (pinned in mcap_reader/package-lock.json) are installed once
# into the build tree (mcap_reader/setup.sh). Exit 77 (CTest SKIP) only when
# they are not installed and the npm registry cannot be reached; any other
# install failure FAILs.
set -euo pipefail
: "${SHOAL_BIN:?SHOAL_BIN must point at the bin directory of the build}"
: "${SHOAL_BUILD:?SHOAL_BUILD must point at the build directory}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must point at the source tree}"
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }

source "$here/mcap_reader/setup.sh"
check() { check_run_mcap "$1"; }

work=$(mktemp -d /tmp/shoal-mcap.XXXXXX)
trap 'rm -rf "$work"' EXIT

"$SHOAL_BIN/shoal-plot-fixture" "$work/run" --seconds 20 --log-level warn
"$SHOAL_BIN/shoal-plot" "$work/run" --mcap --log-level warn
[[ -s "$work/run/run.mcap" ]] || fail "shoal-plot --mcap wrote no run.mcap"
[[ ! -e "$work/run/replay.html" ]] || fail "--mcap alone must not write the pictures"
check "$work/run" || fail "run.mcap does not pass the reference reader checks"

# Negative controls: each must make the checker fail.
expect_fail() {
  local what=$1 dir=$2
  if check "$dir" >"$work/neg.log" 2>&1; then
    cat "$work/neg.log" >&2
    fail "the checker accepted $what"
  fi
  echo "negative control ($what): rejected: $(grep -m1 FAIL "$work/neg.log" || true)"
}
cp -r "$work/run" "$work/flipped"
size=$(stat -c %s "$work/flipped/run.mcap")
offset=$((size / 3))
byte=$(od -An -tu1 -j "$offset" -N1 "$work/flipped/run.mcap" | tr -d ' ')
printf "$(printf '\\%03o' $(((byte + 1) % 256)))" |
  dd of="$work/flipped/run.mcap" bs=1 seek="$offset" conv=notrunc status=none
expect_fail "a flipped byte in the data section" "$work/flipped"

cp -r "$work/run" "$work/truncated"
truncate -s $((size - 30)) "$work/truncated/run.mcap"
expect_fail "a truncated file" "$work/truncated"

cp -r "$work/run" "$work/moved"
sed -i '5s/^\([^,]*,[^,]*,\)[^,]*/\199.25/' "$work/moved/trajectories.csv"
expect_fail "a trajectory that differs from the recording" "$work/moved"

# The channels' offered_qos_profiles must be checked against shoal.xml: a
# source tree whose record writer is best-effort and volatile must fail.
mkdir -p "$work/other-source/deploy/qos"
sed -e '/profile_name="shoal_record_writer"/,/<\/data_writer>/{s/RELIABLE/BEST_EFFORT/;s/TRANSIENT_LOCAL/VOLATILE/}' \
  "$SHOAL_SOURCE/deploy/qos/shoal.xml" >"$work/other-source/deploy/qos/shoal.xml"
cmp -s "$SHOAL_SOURCE/deploy/qos/shoal.xml" "$work/other-source/deploy/qos/shoal.xml" && fail "the QoS control changed nothing"
if SHOAL_SOURCE="$work/other-source" check "$work/run" >"$work/neg.log" 2>&1; then
  cat "$work/neg.log" >&2
  fail "the checker accepted offered_qos_profiles that are not the record writer's profile"
fi
grep -q "offered_qos_profiles" "$work/neg.log" || { cat "$work/neg.log" >&2; fail "the QoS mismatch was not named"; }
echo "negative control (a QoS profile other than the channels'): rejected: $(grep -m1 FAIL "$work/neg.log" || true)"

echo "PASS: run.mcap read by @mcap/core, every message decoded and equal to the run directory"
