#!/usr/bin/env bash
# Revocation while a run goes on. A secure real-time run of static.yaml; once
# the world has all 13 agents, agent 5's certificate is revoked in the
# credentials directory (make-credentials.sh --revoke agent_5). The launcher
# copies the new CRL into every bundle, the world reads it, and from then on it
# refuses robot 5's commands and sends it no views: within the stated time
# (REVOKE_LIMIT_S of the CRL's change), recorded in world.json "revocations" and
# events.csv, robot 5 stands still from the step it was revoked at, and every
# other robot is unaffected (never lost, still moving). The run starting at all
# is the control of the world's other check: every agent's commands came from a
# writer whose GUID derives from its own certificate subject (none refused).
TEST_NAME=security_revoked_while_running
source "$(dirname "$0")/common.sh"
require_secure_runtime

# Stated: the launcher forwards within 0.5 s, the world polls every 0.2 s and
# acts at its next tick; 5 s leaves room for a machine at load 40 (measured
# 0.3-2.2 s, docs/security-hardening.md).
readonly REVOKE_LIMIT_S=5
readonly REVOKED=5

creds=$WORK/creds
make_credentials 13 "$creds"
out=$WORK/run
SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$SHOAL_SOURCE/deploy/scenarios/static.yaml" \
  --secure "$creds" --domain "$DOMAIN" --out "$out" --realtime --rate 1 \
  > "$WORK/launch.log" 2>&1 &
launcher=$!
BG_PIDS+=("$launcher")
wait_agents_ready "$out" "$launcher"
grep -q "revocation while running: watching" "$out/logs/world.log" || fail "the world does not watch the CRL"
sleep 2  # a few seconds of normal stepping first (the run lasts about 55 s at rate 1: room for a slow make-credentials.sh)
make_credentials 13 "$creds" --revoke "agent_$REVOKED"
revoked_at=$(stat -c %.9Y "$creds/identity_ca.crl.pem")
pass "agent $REVOKED revoked in $creds/identity_ca.crl.pem while the run goes on"

rc=0
wait "$launcher" || rc=$?
((rc == 0)) || { tail -n 30 "$WORK/launch.log" >&2; fail "the launcher exited $rc"; }
w=$out/world.json
expect "$w" '.started and (.reason == "escaped" or .reason == "t_max")' "the run went to its end"
expect "$w" ".revocations | length == 1 and .[0].robot == $REVOKED and .[0].subject == \"CN=agent_$REVOKED,O=shoal\"" \
  "world.json records the revocation of robot $REVOKED with its subject"
serial=$(openssl x509 -in "$creds/agent_$REVOKED/cert.pem" -noout -serial | cut -d= -f2)
expect "$w" ".revocations[0].serial == \"$serial\"" "the revoked serial is agent $REVOKED's certificate's"
delay=$(jq -r ".revocations[0].detected_epoch_s - $revoked_at" "$w")
echo "revocation took effect $delay s after the CRL changed"
jq -e "$delay >= 0 and $delay < $REVOKE_LIMIT_S" <<< 'null' > /dev/null ||
  fail "the revocation took effect after $delay s (limit $REVOKE_LIMIT_S s)"
pass "the world acted on the revocation $delay s after the CRL changed (limit $REVOKE_LIMIT_S s)"
expect "$w" ".lost_robots == [$REVOKED] and (.losses | length == 1) and .losses[0].robot == $REVOKED and .losses[0].rejoined_step == null" \
  "robot $REVOKED is lost for good; no other robot was ever lost"
expect "$w" '.ignored_commands.foreign_identity == 0' "no honest agent's command was refused for its identity"
grep -q "agent_lost,$REVOKED,.*certificate revoked" "$out/events.csv" || fail "events.csv has no agent_lost row naming the revocation"
pass "events.csv records robot $REVOKED lost because its certificate was revoked"

# The record of motion: robot 5 stands still from the revocation on, the others move.
step=$(jq -r '.revocations[0].step' "$w")
t_rev=$(jq -r '.revocations[0].time_s' "$w")
awk -F, -v id=$REVOKED -v t0="$t_rev" '
  NR > 1 && $1 + 0 >= t0 + 0.15 {
    key = $2
    if (!(key in x)) { x[key] = $3; y[key] = $4 }
    else if ($3 != x[key] || $4 != y[key]) moved[key] = 1
  }
  END {
    if (!(id in x)) { print "no rows of robot " id " after the revocation"; exit 1 }
    if (id in moved) { print "robot " id " moved after its revocation"; exit 1 }
    n = 0; for (k in x) if (k != id && (k in moved)) n++
    print n " other robots moved after the revocation"
    if (n < 6) exit 1
  }' "$out/trajectories.csv" > "$WORK/motion.txt" || fail "$(cat "$WORK/motion.txt")"
pass "robot $REVOKED stands still after step $step; $(cat "$WORK/motion.txt")"
grep -q "agent $REVOKED: certificate .* revoked" "$out/logs/world.log" || fail "the world's log does not say it"
pass "the world's log names the revoked certificate"
