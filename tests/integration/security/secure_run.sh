#!/usr/bin/env bash
# Issue 5, test 1: a secure 13-agent lock-step run succeeds and its trajectories are byte-identical
# to the plain run's. Also: --secure is really in force (a run where agent 5 holds agent 6's
# permissions fails, and agent 5's log names the likely cause), and the cost of security is printed
# (start-up and lock-step steps/s from world.json, same scenario, same machine).
TEST_NAME=security_secure_run
source "$(dirname "$0")/common.sh"
require_secure_runtime

scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
creds=$WORK/creds
make_credentials 13 "$creds"

launch plain "$scenario"
launch secure "$scenario" --secure "$creds"

for run in plain secure; do
  expect "$WORK/$run/summary.json" '.complete == true' "$run run complete"
  [[ -s $WORK/$run/trajectories.csv ]] || fail "$run run wrote no trajectories.csv"
done
expect "$WORK/secure/world.json" '.started == true and .lost_robots == [] and .missing_commands == 0' \
  "secure run: all 13 agents started, none lost, no missing command"
[[ $(jq -r .success "$WORK/plain/summary.json") == $(jq -r .success "$WORK/secure/summary.json") ]] ||
  fail "secure and plain runs disagree on success"
cmp "$WORK/plain/trajectories.csv" "$WORK/secure/trajectories.csv" ||
  fail "secure trajectories.csv differs from the plain run's"
pass "secure trajectories.csv is byte-identical to the plain run's ($(wc -l <"$WORK/secure/trajectories.csv") lines)"
# A secure observer ends without deleting its participant once the files are
# written (deleting it mid-handshake with a refused peer once hung it for good).
grep -q "exit 0 without deleting the participant (a secure run)" "$WORK/secure/logs/observer.log" ||
  fail "the secure observer did not say it ended without deleting its participant: $(tail -n 1 "$WORK/secure/logs/observer.log")"
grep -q "without deleting the participant" "$WORK/plain/logs/observer.log" &&
  fail "the plain run's observer skipped its teardown (only a secure one should)"
pass "the secure observer ended after writing its files without deleting its participant; the plain one tore down"

# --secure is not decoration: with agent 6's permissions in agent 5's place the run must fail,
# and agent 5 must say why (Fast DDS alone says only "initialization error").
broken=$WORK/creds-broken
cp -a "$creds" "$broken"
cp "$creds/agent_6/permissions.p7s" "$broken/agent_5/permissions.p7s"
rc=0
SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --secure "$broken" --domain "$DOMAIN" \
  --out "$WORK/broken" --start-timeout 10 >"$WORK/broken.launch.log" 2>&1 || rc=$?
((rc != 0)) || fail "a secure run with agent 6's permissions for agent 5 succeeded"
pass "a secure run with agent 6's permissions for agent 5 fails (exit $rc)"
grep -q "likely cause: no grant for the certificate's subject 'CN=agent_5,O=shoal'" "$WORK/broken/logs/agent-5.log" ||
  fail "agent 5's log does not name the likely cause (see $WORK/broken/logs/agent-5.log)"
pass "agent 5's log names the likely cause (no grant for its subject)"

# The cost, same scenario and machine (one run each: see deploy/security/measure-overhead.sh for repeats).
for run in plain secure; do
  jq -r --arg run "$run" --arg wall "$(cat "$WORK/$run.wall_s")" \
    '"measure [\($run)]: launch wall \($wall | tonumber * 1000 | round / 1000) s, start barrier \(.start_wait_s * 1000 | round / 1000) s, \(.steps) steps in \(.run_wall_s * 1000 | round / 1000) s = \(.steps_per_s | round) steps/s"' \
    "$WORK/$run/world.json"
done
