#!/usr/bin/env bash
# Issue 5, test 5: permissions signed by the agent's own key, or by a rogue CA with the same subject
# name as the Permissions CA, are rejected. The forged document grants agent 2 agent 1's topics;
# each attacker sets its local trust so that its own participant accepts the forgery, and the world
# (a probe with the world's credentials) must still refuse it. The control: the very same document
# signed by the real Permissions CA is accepted, so only the signature makes the difference.
# An informational last phase shows why make-credentials.sh uses two CAs: with one CA for
# identities and permissions, Fast DDS 2.9.1 accepts the self-signed forgery (CVE-2023-24010).
TEST_NAME=security_forged_permissions
source "$(dirname "$0")/common.sh"

creds=$WORK/creds
make_credentials 2 "$creds"
forge=$WORK/forge
mkdir -p "$forge"
view=$(unique_marker VIEW)
attack=$(unique_marker ATTACK)

sign() {  # sign SIGNER_CERT SIGNER_KEY IN OUT
  openssl smime -sign -text -signer "$1" -inkey "$2" -in "$3" -out "$4" 2>>"$forge/openssl.log" ||
    fail "openssl could not sign $3"
}

# The forged grant: agent 1's permissions, re-addressed to agent 2's subject.
sed -e 's#<subject_name>CN=agent_1,O=shoal</subject_name>#<subject_name>CN=agent_2,O=shoal</subject_name>#' \
    -e 's#<grant name="agent_1">#<grant name="agent_2">#' "$creds/agent_1/permissions.xml" >"$forge/forged.xml"
grep -q 'CN=agent_2,O=shoal' "$forge/forged.xml" && grep -q 'rt/shoal/agent_1/sensor' "$forge/forged.xml" ||
  fail "could not write the forged permissions"

# (a) signed with agent 2's own identity key; trusted locally through the Identity CA
sign "$creds/agent_2/cert.pem" "$creds/agent_2/key.pem" "$forge/forged.xml" "$forge/own.p7s"
sign "$creds/agent_2/cert.pem" "$creds/agent_2/key.pem" "$creds/governance.xml" "$forge/own-governance.p7s"
# (b) the same, with the real Permissions CA's certificate first in the local trust file, so the
#     subject name this participant announces for its Permissions CA is the genuine one
cat "$creds/permissions_ca.cert.pem" "$creds/identity_ca.cert.pem" >"$forge/own-trust.pem"
# (c) a rogue CA with exactly the Permissions CA's subject name
openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 30 \
  -subj "/O=shoal/CN=permissions_ca" -keyout "$forge/rogue.key" -out "$forge/rogue.pem" 2>>"$forge/openssl.log" ||
  fail "openssl could not make the rogue CA"
[[ $(openssl x509 -in "$forge/rogue.pem" -noout -subject) == $(openssl x509 -in "$creds/permissions_ca.cert.pem" -noout -subject) ]] ||
  fail "the rogue CA's subject differs from the Permissions CA's"
sign "$forge/rogue.pem" "$forge/rogue.key" "$forge/forged.xml" "$forge/rogue.p7s"
sign "$forge/rogue.pem" "$forge/rogue.key" "$creds/governance.xml" "$forge/rogue-governance.p7s"
# control: signed by the real Permissions CA
sign "$creds/permissions_ca.cert.pem" "$creds/ca/permissions_ca.key.pem" "$forge/forged.xml" "$forge/real.p7s"

attacker() {  # attacker NAME ARGS...: agent 2's identity with the given documents, attacking agent 1
  local name=$1
  shift
  probe_bg "$WORK/$name.json" --secure "$creds" --identity agent_2 --name "$name" \
    --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd --payload "$attack" --marker "$view" --duration 6 \
    --stop-when received --retry-after 2 "$@"
}

probe_bg "$WORK/world.json" --secure "$creds" --identity world --name shoal-world \
  --write rt/shoal/agent_1/sensor --read rt/shoal/agent_1/cmd --payload "$view" --marker "$attack" --duration 10
world_pid=$PROBE_PID
attacker own-key --permissions "$forge/own.p7s" --governance "$forge/own-governance.p7s" \
  --permissions-ca "$creds/identity_ca.cert.pem"
own_pid=$PROBE_PID
attacker own-key-genuine-ca-name --permissions "$forge/own.p7s" --governance "$forge/own-governance.p7s" \
  --permissions-ca "$forge/own-trust.pem"
own2_pid=$PROBE_PID
attacker rogue-ca --permissions "$forge/rogue.p7s" --governance "$forge/rogue-governance.p7s" \
  --permissions-ca "$forge/rogue.pem"
rogue_pid=$PROBE_PID
probe "$WORK/control.json" --secure "$creds" --identity agent_2 --name control \
  --permissions "$forge/real.p7s" --read rt/shoal/agent_1/sensor --write rt/shoal/agent_1/cmd \
  --payload control --marker "$view" --duration 6 --stop-when received --linger 1 --retry-after 3
for pid in "$own_pid" "$own2_pid" "$rogue_pid" "$world_pid"; do wait_probe "$pid"; done

expect "$WORK/control.json" '.readers[0].created and .readers[0].marker_samples > 0 and .writers[0].matched_max > 0' \
  "control: the forged grant signed by the real Permissions CA is accepted (agent 2 reads agent 1's views)"
expect "$WORK/world.json" '.readers[0].samples_received > 0' "control: the world received the control's commands"
for name in own-key own-key-genuine-ca-name rogue-ca; do
  expect "$WORK/$name.json" '.participant.created and .readers[0].created and .writers[0].created' \
    "$name: the attacker's own participant accepts its forgery (it creates the endpoints)"
  expect "$WORK/$name.json" '.attempts >= 2' "$name: the attacker retried with fresh participants"
  expect "$WORK/$name.json" '.readers[0].matched_max == 0 and .readers[0].samples_received == 0' \
    "$name: the attacker reads nothing of agent 1"
  expect "$WORK/$name.json" '.writers[0].matched_max == 0' "$name: no reader matches the attacker's command writer"
done
expect "$WORK/world.json" '.readers[0].marker_samples == 0' "the world received no forged command"
grep -q 'PermissionsCA differs\|Failed verification of the permissions' "$WORK/world.err" ||
  fail "the world's log names no permissions refusal"
pass "the world's log names the refusals ($(grep -c 'Error validating remote permissions' "$WORK/world.err") remote permissions refused)"

# --- informational: one CA for everything (what make-credentials.sh avoids)
single=$WORK/single-ca
mkdir -p "$single/world" "$single/agent_2"
cat >"$single/ext.cnf" <<'EOF'
[ req ]
distinguished_name = dn
[ dn ]
[ ca ]
basicConstraints = critical, CA:true
keyUsage = critical, digitalSignature, keyCertSign, cRLSign
[ leaf ]
basicConstraints = critical, CA:false
keyUsage = critical, digitalSignature, keyAgreement
EOF
openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 30 -config "$single/ext.cnf" \
  -extensions ca -subj "/O=shoal/CN=single_ca" -keyout "$single/ca.key" -out "$single/ca.pem" 2>>"$forge/openssl.log"
for who in world agent_2; do
  openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 30 -config "$single/ext.cnf" \
    -extensions leaf -subj "/O=shoal/CN=$who" -CA "$single/ca.pem" -CAkey "$single/ca.key" \
    -keyout "$single/$who/key.pem" -out "$single/$who/cert.pem" 2>>"$forge/openssl.log"
done
sign "$single/ca.pem" "$single/ca.key" "$creds/governance.xml" "$single/governance.p7s"
sign "$single/ca.pem" "$single/ca.key" "$creds/world/permissions.xml" "$single/world/permissions.p7s"
sign "$single/agent_2/cert.pem" "$single/agent_2/key.pem" "$forge/forged.xml" "$single/agent_2/permissions.p7s"
cp "$single/ca.pem" "$single/identity_ca.cert.pem"
cp "$single/ca.pem" "$single/permissions_ca.cert.pem"
probe_bg "$WORK/single-world.json" --secure "$single" --identity world --name shoal-world \
  --write rt/shoal/agent_1/sensor --read rt/shoal/agent_1/cmd --payload "$view" --marker "$attack" --duration 7
world_pid=$PROBE_PID
probe "$WORK/single-attacker.json" --secure "$single" --identity agent_2 --name self-signed \
  --read rt/shoal/agent_1/sensor --payload "$attack" --marker "$view" --duration 5 --stop-when received --retry-after 3
wait_probe "$world_pid"
if jq -e '.readers[0].marker_samples > 0' "$WORK/single-attacker.json" >/dev/null; then
  echo "note [$TEST_NAME]: with ONE CA, agent 2's self-signed permissions were accepted and it read agent 1's views:"
  echo "note [$TEST_NAME]: CVE-2023-24010 reproduced on this Fast DDS build; two CAs are required."
else
  echo "note [$TEST_NAME]: with one CA the self-signed permissions were refused too (this Fast DDS build has the CVE-2023-24010 fix)."
fi
