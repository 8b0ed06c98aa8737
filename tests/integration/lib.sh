# Shared shell helpers of the integration tests. Source it; it defines
# functions only. The process and domain helpers are the deploy scripts'
# (deploy/lib/processes.sh, sourced here); the tests add:
#
#   shoal_fail MSG / shoal_pass MSG
#   shoal_require_bins NAME...  fail unless each program is built
#   shoal_leftovers DOMAIN      pids of shoal processes still running on DOMAIN
#   shoal_assert_no_leftovers DOMAIN
#   shoal_test_dir NAME         a fresh directory for one test's files
#   shoal_test_bridge_hosts SW SUBNET NS...  host namespaces on a bridge in namespace SW
#   shoal_test_netns_cleanup DIR TAG NS...   the exit trap of a test that made namespaces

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

# shoal_test_bridge_hosts SW SUBNET NS...: namespace SW holding bridge br0 and, for the I-th NS
# (I from 1), host namespace NS: eth0 at SUBNET<I>/24 (SUBNET ends with a dot), its veth peer pI
# on the bridge, multicast routed via eth0. Fails the test when SW cannot be made.
shoal_test_bridge_hosts() {
  local sw=$1 subnet=$2 i ns
  shift 2
  local hosts=("$@")
  ip netns add "$sw" || shoal_fail "cannot create namespace $sw"
  ip -n "$sw" link add br0 type bridge
  ip -n "$sw" link set br0 up
  for ((i = 1; i <= ${#hosts[@]}; i++)); do
    ns=${hosts[$((i - 1))]}
    ip netns add "$ns"
    ip -n "$ns" link set lo up
    ip -n "$ns" link add eth0 type veth peer name "p$i" netns "$sw"
    ip -n "$sw" link set "p$i" master br0
    ip -n "$sw" link set "p$i" up
    ip -n "$ns" addr add "${subnet}$i/24" dev eth0
    ip -n "$ns" link set eth0 up
    ip -n "$ns" route add 224.0.0.0/4 dev eth0
  done
}

# shoal_test_netns_cleanup DIR TAG NS...: the EXIT trap of a test that made namespaces NS (all
# named TAG-*): stops the tracked processes, SIGKILLs whatever still runs in each NS and deletes
# it (a warning when namespaces TAG-* remain), keeps DIR when the test failed or KEEP_WORK=1 and
# removes it otherwise, then exits with the test's status. Set it with single quotes, so that
# its arguments are read at exit: trap 'shoal_test_netns_cleanup "$dir" "$tag" ...' EXIT
shoal_test_netns_cleanup() {
  local rc=$? dir=$1 tag=$2 ns pid
  shift 2
  shoal_stop_tracked 5
  for ns in "$@"; do
    if ip netns list | grep -qw "$ns"; then
      # Anything still in our namespaces was started here: stop it by PID first.
      for pid in $(ip netns pids "$ns" 2> /dev/null); do kill -KILL "$pid" 2> /dev/null || true; done
      ip netns del "$ns" 2> /dev/null || true
    fi
  done
  if ip netns list | grep -q "^$tag-"; then echo "WARNING: namespaces $tag-* remain" >&2; fi
  [[ ${KEEP_WORK:-0} == 1 || $rc != 0 ]] && echo "work directory kept: $dir" >&2 || rm -rf "$dir"
  exit $rc
}
