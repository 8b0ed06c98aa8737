#!/usr/bin/env bash
# Issue 5, test 6: a revoked agent (CRL) is refused. Agent 2 is revoked with make-credentials.sh
# --revoke; it attacks with its own, otherwise valid credentials and without loading the CRL
# itself. The world (a probe with the world's credentials and the CRL) must refuse it while it
# serves agent 3, the control. A world without the CRL accepts agent 2: the CRL is what refuses it.
TEST_NAME=security_revoked_agent
source "$(dirname "$0")/common.sh"

creds=$WORK/creds
make_credentials 3 "$creds"
make_credentials 3 "$creds" --revoke agent_2
openssl crl -in "$creds/identity_ca.crl.pem" -noout -text | grep -qi "$(openssl x509 -in "$creds/agent_2/cert.pem" -noout -serial | cut -d= -f2)" ||
  fail "agent 2's serial is not in the CRL"
pass "agent 2's certificate serial is listed in identity_ca.crl.pem"
view=$(unique_marker VIEW)
attack=$(unique_marker ATTACK)

world() {  # world OUT.json ARGS...
  local out=$1
  shift
  probe_bg "$out" --secure "$creds" --identity world --name shoal-world \
    --write rt/shoal/agent_2/sensor --write rt/shoal/agent_3/sensor --read rt/shoal/agent_2/cmd --read rt/shoal/agent_3/cmd \
    --payload "$view" --marker "$attack" --duration 8 "$@"
}

world "$WORK/world.json"
world_pid=$PROBE_PID
probe_bg "$WORK/agent3.json" --secure "$creds" --identity agent_3 --name shoal-agent-3 \
  --read rt/shoal/agent_3/sensor --write rt/shoal/agent_3/cmd --payload legit --marker "$view" \
  --duration 6 --stop-when received --linger 1 --retry-after 3
agent3_pid=$PROBE_PID
probe "$WORK/revoked.json" --secure "$creds" --identity agent_2 --no-crl --name shoal-agent-2 \
  --read rt/shoal/agent_2/sensor --write rt/shoal/agent_2/cmd --payload "$attack" --marker "$view" --duration 5 \
  --stop-when received --retry-after 2
wait_probe "$agent3_pid"
wait_probe "$world_pid"

expect "$WORK/agent3.json" '.readers[0].marker_samples > 0' "control: agent 3 received its views meanwhile"
expect "$WORK/world.json" '.readers[1].samples_received > 0' "control: the world received agent 3's commands"
expect "$WORK/revoked.json" '.participant.created and .readers[0].created and .writers[0].created' \
  "revoked agent 2 (no CRL loaded itself) creates its participant and its own endpoints"
expect "$WORK/revoked.json" '.attempts >= 2' "revoked agent 2 retried with fresh participants"
expect "$WORK/revoked.json" '.readers[0].matched_max == 0 and .readers[0].samples_received == 0' \
  "revoked agent 2 receives none of its views"
expect "$WORK/revoked.json" '.writers[0].matched_max == 0' "no reader matches revoked agent 2's command writer"
expect "$WORK/world.json" '.readers[0].samples_received == 0 and .writers[0].matched_max == 0' \
  "the world matched nothing of agent 2 and received none of its commands"

# The revoked agent with the CRL loaded cannot even start, and the diagnosis says why.
probe "$WORK/revoked-with-crl.json" --secure "$creds" --identity agent_2 --name shoal-agent-2 \
  --read rt/shoal/agent_2/sensor --duration 0.2
expect "$WORK/revoked-with-crl.json" '.participant.created == false' "revoked agent 2 with the CRL: participant refused"
expect "$WORK/revoked-with-crl.json" '.participant.diagnosis | any(.cause | test("revoked"))' \
  "the diagnosis names the revocation"

# Control: without the CRL the world accepts agent 2, so the CRL is what refused it above.
world "$WORK/world-no-crl.json" --no-crl
world_pid=$PROBE_PID
probe "$WORK/revoked-vs-no-crl.json" --secure "$creds" --identity agent_2 --no-crl --name shoal-agent-2 \
  --read rt/shoal/agent_2/sensor --marker "$view" --duration 6 --stop-when received --retry-after 3
wait_probe "$world_pid"
expect "$WORK/revoked-vs-no-crl.json" '.readers[0].marker_samples > 0' \
  "control: a world that does not load the CRL serves agent 2"
