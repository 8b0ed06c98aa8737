#!/usr/bin/env bash
# Issue 5, test 2: a process holding agent 2's credentials cannot create a reader on agent 1's sensor
# topic nor a writer on agent 1's cmd topic. Also checks the rest of the grants make-credentials.sh
# writes: each identity gets exactly its own topics, and the fnmatch pitfalls (agent_1 vs agent_10,
# '*' across '/') do not open anything. The control: the same credentials do create their own
# endpoints, so every refusal below is the permissions' doing.
TEST_NAME=security_local_grants
source "$(dirname "$0")/common.sh"

creds=$WORK/creds
make_credentials 12 "$creds"

# try IDENTITY OUT.json ARGS...: one participant trying several endpoints at once.
try() {
  local identity=$1 out=$2
  shift 2
  probe "$out" --secure "$creds" --identity "$identity" --name "probe-$identity" --duration 0.2 "$@"
  expect "$out" '.participant.created' "$identity: secure participant created"
}

# --- the attack: agent 2 on agent 1's topics
try agent_2 "$WORK/attack.json" --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd
expect "$WORK/attack.json" '.readers[0].created == false' "agent_2 cannot create a reader on rt/shoal/agent_1/sensor"
expect "$WORK/attack.json" '.writers[0].created == false' "agent_2 cannot create a writer on rt/shoal/agent_1/cmd"

# --- control: agent_2 creates its own endpoints with the same participant set-up
try agent_2 "$WORK/own.json" --read rt/shoal/agent_2/sensor --write rt/shoal/agent_2/cmd --write rt/shoal/agent_2/debug
expect "$WORK/own.json" '[.readers[], .writers[]] | length == 3 and all(.created)' \
  "control: agent_2 creates its own sensor reader, cmd writer and debug writer"

# --- agent 1: nothing beyond its three grants, in particular nothing of agent 10/11 or the world
try agent_1 "$WORK/agent1.json" \
  --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd --write rt/shoal/agent_1/debug \
  --read rt/shoal/agent_10/sensor --read rt/shoal/agent_11/sensor --write rt/shoal/agent_10/cmd \
  --write rt/shoal/agent_1/sensor --read rt/shoal/agent_1/cmd --read rt/shoal/agent_1/debug \
  --read rt/shoal/agent_1/sensor/x --read rt/shoal/agent_1 --read 'rt/shoal/agent_*/sensor' \
  --read rt/shoal/world/state --read rt/shoal/world/run --read rt/shoal/world/end --write rt/shoal/world/state
expect "$WORK/agent1.json" '[.readers[0], .writers[0], .writers[1]] | all(.created)' \
  "agent_1 creates its own sensor reader, cmd writer and debug writer"
expect "$WORK/agent1.json" '[.readers[1:][], .writers[2:][]] | length == 13 and all(.created | not)' \
  "agent_1 is refused agent 10/11 topics, the wrong direction on its own, sub-topics, wildcards and world topics"

# --- agent 10 (the fnmatch prefix case seen from the other side)
try agent_10 "$WORK/agent10.json" --read rt/shoal/agent_10/sensor --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd
expect "$WORK/agent10.json" '.readers[0].created and (.readers[1].created | not) and (.writers[0].created | not)' \
  "agent_10 reads its own sensor but nothing of agent 1"

# --- world: publishes views and world topics, reads commands; never the reverse, never debug
try world "$WORK/world.json" \
  --write rt/shoal/agent_1/sensor --write rt/shoal/agent_12/sensor --read rt/shoal/agent_1/cmd --read rt/shoal/agent_12/cmd \
  --write rt/shoal/world/state --write rt/shoal/world/run --write rt/shoal/world/end \
  --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd --read rt/shoal/agent_1/debug --read rt/shoal/agent_13/cmd \
  --read rt/shoal/world/state
expect "$WORK/world.json" '[.writers[0,1,2,3,4], .readers[0,1]] | all(.created)' \
  "world creates sensor writers, world-topic writers and cmd readers for agents 1..12"
expect "$WORK/world.json" '[.readers[2,3,4,5], .writers[5]] | all(.created | not)' \
  "world is refused sensor reading, cmd writing, debug, agents beyond N and reading its own state"

# --- observer: read-only on its topics
try observer "$WORK/observer.json" \
  --read rt/shoal/world/state --read rt/shoal/world/run --read rt/shoal/world/end --read rt/shoal/agent_1/debug \
  --read rt/shoal/agent_12/debug --write rt/shoal/world/state --write rt/shoal/agent_1/debug \
  --read rt/shoal/agent_1/sensor --read rt/shoal/agent_1/cmd
expect "$WORK/observer.json" '[.readers[0,1,2,3,4]] | all(.created)' \
  "observer reads state, run, end and every agent's debug"
expect "$WORK/observer.json" '[.writers[0,1], .readers[5,6]] | all(.created | not)' \
  "observer writes nothing and reads no sensor or cmd topic"
