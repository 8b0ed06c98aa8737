#!/usr/bin/env bash
# shoal-manifest on the shipped example manifest (good: exit 0), on a broken
# copy of it (every problem as file:line: field: reason, exit 2), and one
# host's share as launch-host.sh reads it.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
shoal_require_bins shoal-manifest
example=$SHOAL_SOURCE/deploy/hosts/swarm.example.yaml
dir=$(shoal_test_dir install_manifest_cli)

out=$("$SHOAL_BIN/shoal-manifest" check "$example" 2>&1) || shoal_fail "the example manifest does not check: $out"
[[ $out == "$example: 3 hosts, 13 agents, domain 7, discovery server: good" ]] || shoal_fail "check printed '$out'"

share=$("$SHOAL_BIN/shoal-manifest" host "$example" robot-a) || shoal_fail "host robot-a failed"
for line in roles=agents agents=1,2,3,4,5,6,7 domain=7 discovery=server server_address=192.168.10.1:11811 \
            "scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml"; do
  grep -qx -- "$line" <<<"$share" || shoal_fail "host robot-a's share lacks '$line': $share"
done

# Robot 7 on both agent hosts, so robot 13 on none; an unknown server host.
broken=$dir/broken.yaml
sed -e 's/agents: 8-13/agents: 7-12/' -e 's/server: base/server: bse/' \
    -e "s|^scenario: .*|scenario: $SHOAL_SOURCE/deploy/scenarios/static.yaml|" "$example" > "$broken"
"$SHOAL_BIN/shoal-manifest" check "$broken" > "$dir/out.log" 2> "$dir/err.log"
rc=$?
((rc == 2)) || shoal_fail "a broken manifest exited $rc, want 2"
want="$broken:9: discovery.server: unknown host 'bse' (hosts: base, robot-a, robot-b)
$broken:22: hosts[2].agents: agent 7 is also on hosts[1] (robot-a)
$broken:11: hosts: robot(s) 13 of the scenario run on no host"
[[ $(cat "$dir/err.log") == "$want" ]] || { diff <(echo "$want") "$dir/err.log" >&2; shoal_fail "unexpected messages"; }
[[ ! -s $dir/out.log ]] || shoal_fail "a broken manifest printed on stdout"
rm -rf "$dir"
shoal_pass "shoal-manifest: the example checks, a broken copy is refused with file:line: field: reason, exit 2"
