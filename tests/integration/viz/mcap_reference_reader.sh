#!/usr/bin/env bash
# run.mcap (shoal-plot --mcap) read by the MCAP reference reader from the npm
# registry (@mcap/core), every CDR message decoded with its ros2msg schema by
# Foxglove's ROS 2 decoder, and compared with the run directory's CSV/JSON
# (mcap_reader/check_run_mcap.cjs). Negative controls (a flipped payload byte,
# a truncated file, a changed trajectory value) prove the checks can fail.
#
# The npm packages (pinned in mcap_reader/package-lock.json) are installed once
# into the build tree. Exit 77 (CTest SKIP) only when they are not installed
# and the npm registry cannot be reached; any other install failure FAILs.
set -euo pipefail
: "${SHOAL_BIN:?SHOAL_BIN must point at the bin directory of the build}"
: "${SHOAL_BUILD:?SHOAL_BUILD must point at the build directory}"
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }

command -v node >/dev/null || fail "node is not installed (deploy/install-deps.sh installs nodejs npm)"
command -v npm >/dev/null || fail "npm is not installed (deploy/install-deps.sh installs nodejs npm)"

npm_dir="$SHOAL_BUILD/test-npm/mcap_reader"
mkdir -p "$npm_dir"
installed() {
  cmp -s "$here/mcap_reader/package-lock.json" "$npm_dir/package-lock.json" &&
    (cd "$npm_dir" && npm ls --omit=dev >/dev/null 2>&1)
}
if ! installed; then
  cp "$here/mcap_reader/package.json" "$here/mcap_reader/package-lock.json" "$npm_dir/"
  if ! (cd "$npm_dir" && timeout 300 npm ci --no-audit --no-fund >"$npm_dir/npm-ci.log" 2>&1); then
    if ! timeout 30 npm ping >/dev/null 2>&1; then
      rm -f "$npm_dir/package-lock.json"
      echo "SKIP: the npm registry is unreachable and @mcap/core is not installed in $npm_dir"
      exit 77
    fi
    cat "$npm_dir/npm-ci.log" >&2
    fail "npm ci of the MCAP reader packages failed although the registry is reachable"
  fi
fi
cp "$here/mcap_reader/check_run_mcap.cjs" "$npm_dir/"
check() { node "$npm_dir/check_run_mcap.cjs" "$1"; }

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

echo "PASS: run.mcap read by @mcap/core, every message decoded and equal to the run directory"
