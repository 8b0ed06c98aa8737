# Source it: installs the MCAP reader packages (pinned in package-lock.json)
# once into $SHOAL_BUILD/test-npm/mcap_reader and defines
#   check_run_mcap RUN_DIR   the reference reader checks of RUN_DIR/run.mcap
# Exits 77 (CTest SKIP) only when the packages are not installed and the npm
# registry cannot be reached; any other install failure exits 1.
: "${SHOAL_BUILD:?SHOAL_BUILD must point at the build directory}"
mcap_reader_src=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
command -v node >/dev/null || { echo "FAIL: node is not installed (deploy/install-deps.sh installs nodejs npm)" >&2; exit 1; }
command -v npm >/dev/null || { echo "FAIL: npm is not installed (deploy/install-deps.sh installs nodejs npm)" >&2; exit 1; }

mcap_reader_dir="$SHOAL_BUILD/test-npm/mcap_reader"
mkdir -p "$mcap_reader_dir"
mcap_reader_installed() {
  cmp -s "$mcap_reader_src/package-lock.json" "$mcap_reader_dir/package-lock.json" &&
    (cd "$mcap_reader_dir" && npm ls --omit=dev >/dev/null 2>&1)
}
if ! mcap_reader_installed; then
  cp "$mcap_reader_src/package.json" "$mcap_reader_src/package-lock.json" "$mcap_reader_dir/"
  if ! (cd "$mcap_reader_dir" && timeout 300 npm ci --no-audit --no-fund >"$mcap_reader_dir/npm-ci.log" 2>&1); then
    if ! timeout 30 npm ping >/dev/null 2>&1; then
      rm -f "$mcap_reader_dir/package-lock.json"
      echo "SKIP: the npm registry is unreachable and @mcap/core is not installed in $mcap_reader_dir"
      exit 77
    fi
    cat "$mcap_reader_dir/npm-ci.log" >&2
    echo "FAIL: npm ci of the MCAP reader packages failed although the registry is reachable" >&2
    exit 1
  fi
fi
cp "$mcap_reader_src/check_run_mcap.cjs" "$mcap_reader_dir/"
check_run_mcap() { node "$mcap_reader_dir/check_run_mcap.cjs" "$1"; }
