# Shared shell helpers of the integration tests. Source it; it defines
# functions only. The process and domain helpers are the deploy scripts'
# (deploy/lib/processes.sh, sourced here); the tests add:
#
#   shoal_fail MSG / shoal_pass MSG
#   shoal_require_bins NAME...  fail unless each program is built
#   shoal_leftovers DOMAIN      pids of shoal processes still running on DOMAIN
#   shoal_assert_no_leftovers DOMAIN
#   shoal_test_dir NAME         a fresh directory for one test's files

source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/deploy/lib/processes.sh"

shoal_fail() { shoal_log "FAIL: $*"; exit 1; }
shoal_pass() { shoal_log "PASS: $*"; }

shoal_require_bins() {
  local b
  for b in "$@"; do
    [[ -x $SHOAL_BIN/$b ]] || shoal_fail "$SHOAL_BIN/$b is not built"
  done
}

# PIDs of shoal programs whose command line names this domain.
shoal_leftovers() {
  pgrep -f -- "shoal-(world|agent|observer|audit).* --domain $1( |\$)" || true
}

# Fails the test when any shoal process of DOMAIN still runs.
shoal_assert_no_leftovers() {
  local left
  left=$(shoal_leftovers "$1")
  [[ -z $left ]] || { ps -o pid,args -p $left >&2; shoal_fail "processes left running on domain $1: $left"; }
}

# A fresh directory for one test's files, under the build tree when known.
shoal_test_dir() {
  local base=${SHOAL_BUILD:-${TMPDIR:-/tmp}}/test-runs
  mkdir -p "$base"
  mktemp -d "$base/$1.XXXXXX"
}
