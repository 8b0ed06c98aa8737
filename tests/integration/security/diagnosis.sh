#!/usr/bin/env bash
# Issue 5: when a secure participant cannot be created, the likely cause is printed instead of Fast
# DDS's bare "Cannot create participant due to initialization error". Each case breaks one file of
# agent 1's otherwise good credentials; Fast DDS must refuse the participant, and the diagnosis
# (the DDS runtime's shoal/security/, run by the probe on refusal) must name the cause. The control: the
# unbroken credentials make a participant and the diagnosis finds nothing in them.
TEST_NAME=security_diagnosis
source "$(dirname "$0")/common.sh"

creds=$WORK/creds
make_credentials 2 "$creds"
bad=$WORK/bad
mkdir -p "$bad"
pca=("$creds/permissions_ca.cert.pem" "$creds/ca/permissions_ca.key.pem")

sign_real() {  # sign_real IN OUT [extra smime options]: sign with the real Permissions CA
  local in=$1 out=$2
  shift 2
  openssl smime -sign "$@" -signer "${pca[0]}" -inkey "${pca[1]}" -in "$in" -out "$out" 2>>"$bad/openssl.log" ||
    fail "openssl could not sign $in"
}

# broken CASE PATTERN ARGS...: agent 1 with ARGS overriding a file must be refused, and one finding
# must match the regular expression PATTERN.
broken() {
  local name=$1 pattern=$2
  shift 2
  probe "$WORK/$name.json" --secure "$creds" --identity agent_1 --name "diag-$name" --read rt/shoal/agent_1/sensor \
    --duration 0.2 "$@"
  expect "$WORK/$name.json" '.participant.created == false' "$name: Fast DDS refuses the participant"
  expect "$WORK/$name.json" ".participant.diagnosis | any(.cause | test(\"$pattern\"))" "$name: diagnosis says '$pattern'"
  grep -q 'likely cause:' "$WORK/$name.err" || fail "$name: no 'likely cause:' line on stderr"
}

# --- control
probe "$WORK/good.json" --secure "$creds" --identity agent_1 --name diag-good --read rt/shoal/agent_1/sensor --duration 0.2
expect "$WORK/good.json" '.participant.created and .readers[0].created' "control: agent 1's credentials work"
probe "$WORK/good-diagnosis.json" --secure "$creds" --identity agent_1 --diagnose-only
expect "$WORK/good-diagnosis.json" '.diagnosis == []' "control: the diagnosis finds nothing wrong in good credentials"

# --- wrong subject order (the name as openssl -subj writes it, not RFC 2253)
sed 's#<subject_name>CN=agent_1,O=shoal</subject_name>#<subject_name>O=shoal,CN=agent_1</subject_name>#' \
  "$creds/agent_1/permissions.xml" >"$bad/order.xml"
sign_real "$bad/order.xml" "$bad/order.p7s" -text
broken subject-order "wrong subject order" --permissions "$bad/order.p7s"

# --- unsigned permissions (the XML itself)
broken unsigned "plain XML, not S/MIME-signed" --permissions "$creds/agent_1/permissions.xml"

# --- signed without -text
sign_real "$creds/agent_1/permissions.xml" "$bad/notext.p7s"
broken no-text "signed without -text" --permissions "$bad/notext.p7s"

# --- governance signed by someone else (agent 1's own key)
openssl smime -sign -text -signer "$creds/agent_1/cert.pem" -inkey "$creds/agent_1/key.pem" \
  -in "$creds/governance.xml" -out "$bad/governance.p7s" 2>>"$bad/openssl.log"
broken foreign-signer "governance is not signed by the Permissions CA.*signer: 'CN=agent_1,O=shoal'" \
  --governance "$bad/governance.p7s"

# --- missing file
broken missing "missing or unreadable" --cert "$bad/no-such-cert.pem"

# --- key of another identity
broken wrong-key "does not belong to" --key "$creds/agent_2/key.pem"

# --- permissions of another identity
broken other-grant "no grant for the certificate's subject" --permissions "$creds/agent_2/permissions.p7s"

# --- permissions past their validity
sed -e 's#<not_before>[^<]*</not_before>#<not_before>2020-01-01T00:00:00</not_before>#' \
    -e 's#<not_after>[^<]*</not_after>#<not_after>2020-02-01T00:00:00</not_after>#' \
  "$creds/agent_1/permissions.xml" >"$bad/expired.xml"
sign_real "$bad/expired.xml" "$bad/expired-permissions.p7s" -text
broken expired-permissions "permissions expired" --permissions "$bad/expired-permissions.p7s"

# --- identity certificate past its validity (signed by the real Identity CA with dates in 2020)
cat >"$bad/ca.cnf" <<EOF
[ ca ]
default_ca = old
[ old ]
database = $bad/index.txt
new_certs_dir = $bad
serial = $bad/serial
default_md = sha256
policy = any
copy_extensions = none
[ any ]
commonName = supplied
organizationName = optional
[ leaf ]
basicConstraints = critical, CA:false
keyUsage = critical, digitalSignature, keyAgreement
[ req ]
distinguished_name = dn
[ dn ]
EOF
: >"$bad/index.txt"
echo 01 >"$bad/serial"
openssl req -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -config "$bad/ca.cnf" \
  -subj "/O=shoal/CN=agent_1" -keyout "$bad/old.key" -out "$bad/old.csr" 2>>"$bad/openssl.log"
openssl ca -batch -notext -config "$bad/ca.cnf" -extensions leaf -startdate 20200101000000Z -enddate 20200201000000Z \
  -cert "$creds/identity_ca.cert.pem" -keyfile "$creds/ca/identity_ca.key.pem" -in "$bad/old.csr" \
  -out "$bad/old.pem" 2>>"$bad/openssl.log" || { cat "$bad/openssl.log" >&2; fail "openssl could not issue the expired certificate"; }
broken expired-certificate "identity certificate expired" --cert "$bad/old.pem" --key "$bad/old.key"
