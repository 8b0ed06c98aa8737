#!/usr/bin/env bash
# The soak in short (deploy/soak.sh, 30 minutes at N = 64, is not run in CI): 2 minutes of real
# time at N = 16 on this host, UDP only. It must end, and within its bounds:
#   agent PSS growth after the 30 s warm-up <= 512 kB for every agent (an agent keeps nothing per
#     step: its map is sized at start-up. Measured: at most 3 kB over the 90 s, with agents of
#     about 9 MB PSS; 512 kB over 900 steps catches a leak of 0.6 kB a step, e.g. one kept view),
#   fd growth <= 8 for any process (sockets and SHM files are opened at discovery; measured 0; a
#     leak of one per reconnect or per second would exceed it),
#   the world's and observer's PSS growth <= 0.5 kB per robot and step (both keep the whole run in
#     memory by design: the world's keep-all record topics, the observer's record; measured
#     0.08 kB),
#   stale commands <= 5 % of all commands (an answer that came one tick late: the robot kept its
#     previous command for 0.1 s). Load, not a leak, drives it: measured 0.3 % and 0.95 % at
#     N = 16 on this 2-core machine shared with other jobs (load average 15-40), 3.1 % at N = 64
#     at load 40-77. 5 % (one tick in 20 missed) leaves CI room; deploy/soak.sh's own default is
#     1 %, for a machine that is not shared,
#   and a complete record.
# The figures are printed (soak.json) so a run's margins are visible.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer
dir=$(shoal_test_dir faults-soak-short)
rc=0
"$SHOAL_SOURCE/deploy/soak.sh" --duration "${SOAK_SECONDS:-120}" --agents "${SOAK_AGENTS:-16}" --every 5 --warmup 30 \
  --max-stale-fraction 0.05 --bin "$SHOAL_BIN" --out "$dir/soak" > "$dir/soak.out" 2> "$dir/soak.log" || rc=$?
cat "$dir/soak.out" >&2
[[ -f $dir/soak/soak.json ]] || { tail -20 "$dir/soak.log" >&2; shoal_fail "soak.sh wrote no soak.json (exit $rc)"; }
jq -c '{steps, stale_commands, stale_fraction, agents_pss_growth_kb, agents_pss_kb_end,
        world: .processes.world | {pss_kb, fds, growth_kb_per_robot_step},
        observer: .processes.observer | {pss_kb, fds, growth_kb_per_robot_step}}' "$dir/soak/soak.json" \
  | sed 's/^/MEASURED soak: /' >&2
((rc == 0)) || shoal_fail "a soak bound failed: $(jq -c '.verdicts | with_entries(select(.value == false)) | keys' "$dir/soak/soak.json")"
# The verdicts are computed, not assumed: each must be there and true.
jq -e '.verdicts | length == 7 and all(.[]; . == true)' "$dir/soak/soak.json" > /dev/null || shoal_fail "verdicts: $(jq -c .verdicts "$dir/soak/soak.json")"
shoal_pass "2-minute soak at N=$(jq .agents "$dir/soak/soak.json"): every bound held"
