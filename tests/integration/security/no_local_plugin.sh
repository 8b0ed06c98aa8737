#!/usr/bin/env bash
# Issue 5, test 3: a process holding agent 2's credentials with the local access-control plugin
# switched off creates agent 1's reader and writer (nothing local stops it) but still receives
# nothing and injects nothing: the real shoal-world of a secure run refuses to match it.
# Evidence of "injects nothing": the attacked secure lock-step run writes trajectories byte-identical
# to an unattacked plain run. The control: a probe with agent 1's own credentials, started at the
# same moment, does receive agent 1's views from the same world.
TEST_NAME=security_no_local_plugin
source "$(dirname "$0")/common.sh"
require_secure_runtime

scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
creds=$WORK/creds
make_credentials 13 "$creds"
attack=$(unique_marker ATTACK)

launch plain "$scenario"

# Attacker and control wait for the world; they are stopped (SIGTERM -> report) after the run.
# The attacker adds a fresh participant every 2 s, at most 4 (each one handshakes with every
# secure participant: without a bound they slowed the secure start past its timeout on a loaded
# machine); the last one stays until the end of the run.
probe_bg "$WORK/attacker.json" --secure "$creds" --identity agent_2 --no-access-control --name shoal-agent-2 \
  --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd --payload "$attack" --marker "" --duration 600 \
  --write-period 5 --stop-when received --retry-after 2 --max-participants 4
attacker_pid=$PROBE_PID
probe_bg "$WORK/control.json" --secure "$creds" --identity agent_1 --name control-agent-1 \
  --read rt/shoal/agent_1/sensor --marker "" --duration 600 --stop-when received --retry-after 3 --linger 600
control_pid=$PROBE_PID
sleep 0.5
# The start barrier of a secure run is 5-6 s on an idle 2-core machine; allow for a loaded one.
launch secure "$scenario" --secure "$creds" --start-timeout 90
stop_pid "$attacker_pid"
stop_pid "$control_pid"

expect "$WORK/control.json" '.readers[0].samples_received > 0' \
  "control: agent 1's credentials received agent 1's views from the secure world during the run"
expect "$WORK/attacker.json" '.participant.created and .participant.access_control == false' \
  "attacker: agent 2's credentials, local access-control plugin off"
expect "$WORK/attacker.json" '.attempts >= 2 and .attempts <= 4' \
  "attacker kept trying with fresh participants during the run, at most 4 (--max-participants)"
expect "$WORK/attacker.json" '.readers[0].created and .writers[0].created' \
  "attacker: reader on agent 1's sensor and writer on agent 1's cmd created locally"
expect "$WORK/attacker.json" '.readers[0].matched_max == 0 and .readers[0].samples_received == 0' \
  "attacker received nothing on rt/shoal/agent_1/sensor"
expect "$WORK/attacker.json" '.writers[0].samples_written > 0 and .writers[0].matched_max == 0' \
  "attacker wrote commands on rt/shoal/agent_1/cmd and the world never matched it"
expect "$WORK/secure/summary.json" '.complete == true' "attacked secure run complete"
cmp "$WORK/plain/trajectories.csv" "$WORK/secure/trajectories.csv" ||
  fail "the attacked secure run's trajectories differ from the plain run's: something was injected"
pass "attacked secure run's trajectories are byte-identical to the plain run's: nothing was injected"
