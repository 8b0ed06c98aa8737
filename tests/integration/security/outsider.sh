#!/usr/bin/env bash
# Issue 5, test 4: a participant without credentials sees and injects nothing. A probe with the
# world's credentials plays the world (sensor views out, commands in, like shoal-world); a probe
# with agent 1's credentials is the control that the world was there to be seen. A second, plain
# phase is the control that the outsider would see and inject everything without DDS-Security.
# Controls and attackers alike replace their participant when they got nothing after a few seconds
# (--retry-after): Fast DDS 2.9.1 can leave a pair of secure participants unauthenticated for good
# (see tests/rigs/secure_probe/probe.cpp), and neither a control nor a refusal may rest on that.
TEST_NAME=security_outsider
source "$(dirname "$0")/common.sh"

creds=$WORK/creds
make_credentials 2 "$creds"
view=$(unique_marker VIEW)
attack=$(unique_marker ATTACK)

# --- secure phase
probe_bg "$WORK/world.json" --secure "$creds" --identity world --name shoal-world \
  --write rt/shoal/agent_1/sensor --read rt/shoal/agent_1/cmd --payload "$view" --marker "$attack" --duration 8
world_pid=$PROBE_PID
probe_bg "$WORK/agent1.json" --secure "$creds" --identity agent_1 --name shoal-agent-1 \
  --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd --payload legit --marker "$view" \
  --duration 6 --stop-when received --linger 1 --retry-after 3
agent_pid=$PROBE_PID
probe "$WORK/outsider.json" --name outsider \
  --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd --payload "$attack" --marker "$view" --duration 5 \
  --stop-when received --retry-after 2
wait_probe "$agent_pid"
wait_probe "$world_pid"

expect "$WORK/agent1.json" '.readers[0].marker_samples > 0' "control: agent 1 received the world's views meanwhile"
expect "$WORK/world.json" '.readers[0].samples_received > 0' "control: the world received agent 1's commands meanwhile"
expect "$WORK/outsider.json" '.participant.created and .participant.secure == false' "outsider participant created (no credentials)"
expect "$WORK/outsider.json" '.attempts >= 2' "outsider tried again with fresh participants (a stuck handshake is no excuse)"
expect "$WORK/outsider.json" '.readers[0].created and .writers[0].created' "outsider created its reader and writer locally"
expect "$WORK/outsider.json" '.readers[0].matched_max == 0 and .readers[0].samples_received == 0' \
  "outsider's reader on rt/shoal/agent_1/sensor matched nothing and received nothing"
expect "$WORK/outsider.json" '.writers[0].matched_max == 0 and .writers[0].samples_written > 0' \
  "outsider wrote commands, and no reader matched its writer on rt/shoal/agent_1/cmd"
expect "$WORK/outsider.json" '.discovery.remote_writer_topics == [] and .discovery.remote_reader_topics == []' \
  "outsider discovered no topic at all (discovery is encrypted)"
expect "$WORK/world.json" '.readers[0].marker_samples == 0' "the world received none of the outsider's commands"
expect "$WORK/world.json" '.discovery.unauthorized >= 1' "the world refused the outsider's authentication"

# --- plain control: the same outsider against a world without DDS-Security
probe_bg "$WORK/plain-world.json" --name shoal-world \
  --write rt/shoal/agent_1/sensor --read rt/shoal/agent_1/cmd --payload "$view" --marker "$attack" --duration 6
world_pid=$PROBE_PID
probe "$WORK/plain-outsider.json" --name outsider \
  --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd --payload "$attack" --marker "$view" \
  --duration 5 --stop-when received --linger 1 --retry-after 3
wait_probe "$world_pid"
expect "$WORK/plain-outsider.json" '.readers[0].marker_samples > 0 and (.discovery.remote_writer_topics | any(. == "rt/shoal/agent_1/sensor"))' \
  "control: without DDS-Security the outsider sees the topic and reads agent 1's views"
expect "$WORK/plain-world.json" '.readers[0].marker_samples > 0' \
  "control: without DDS-Security the outsider's commands reach the world"
