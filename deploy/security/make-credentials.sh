#!/usr/bin/env bash
# make-credentials.sh N DIR: every DDS-Security artefact one shoal deployment needs, made with openssl.
#
# Two CAs on purpose. Debian's Fast DDS 2.9.1 lacks the fix for CVE-2023-24010: it accepts a
# permissions document signed by ANY certificate that chains to the permissions CA. With one CA for
# both jobs a robot could sign its own permissions with its identity key and read every sensor.
# So the Identity CA issues identities only (CA:false, pathlen 0) and the Permissions CA signs
# documents only (its keyUsage lacks keyCertSign, so nothing it signed can serve as a certificate).
#
# Idempotent: CAs and identities are made once; documents are rewritten and re-signed only when
# their content changes (e.g. a different N); --revoke adds to the CRL. --force starts afresh.
set -euo pipefail

readonly SCRIPT_NAME=${0##*/}
readonly DOMAIN_MIN=0
readonly DOMAIN_MAX=232   # highest domain id the default RTPS port mapping allows

usage() {
  cat <<EOF
Usage: $SCRIPT_NAME [options] N DIR

Makes, under DIR, for a run with agents 1..N:
  identity_ca.cert.pem      Identity CA (signs identity certificates only)
  permissions_ca.cert.pem   Permissions CA (signs governance and permissions only)
  identity_ca.crl.pem       revocation list of the Identity CA (empty unless --revoke)
  governance.xml/.p7s       domain rules, signed by the Permissions CA
  <name>/cert.pem key.pem permissions.xml permissions.p7s
                            for name in world, observer, agent_1 .. agent_N
  ca/                       CA private keys and the CRL database: keep these off the robots

Options:
  --org O             organisation in every subject name (default: shoal)
  --days D            validity of certificates, documents and CRL in days (default: 3650)
  --revoke NAME       revoke identity NAME (e.g. agent_5) in the CRL; repeatable; permanent
  --rtps-protection K NONE, SIGN or ENCRYPT for whole RTPS messages (default: SIGN)
  --anonymous-subjects  identity subjects CN=p<16 hex> (a keyed hash of the role, key in ca/)
                      instead of CN=world, CN=agent_5, ...: the subject travels in plaintext in
                      DDS discovery (the identity token) and in the handshake; use with the
                      programs' --participant-name anonymous. Switching reissues the identities
  --jobs J            parallel openssl processes (default: number of CPUs)
  --force             delete everything in DIR that this script made and start afresh
  -h, --help          this help

Subject names are written in RFC 2253 order (CN=agent_1,O=shoal), the order Fast DDS compares.
EOF
}

die() { echo "$SCRIPT_NAME: $*" >&2; exit 2; }

org=shoal
days=3650
rtps_protection=SIGN
jobs=$(nproc 2>/dev/null || echo 2)
force=0
anonymous=0
revoke=()
positional=()
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --org) (($# >= 2)) || die "--org needs a value"; org=$2; shift 2 ;;
    --days) (($# >= 2)) || die "--days needs a value"; days=$2; shift 2 ;;
    --revoke) (($# >= 2)) || die "--revoke needs a value"; revoke+=("$2"); shift 2 ;;
    --rtps-protection) (($# >= 2)) || die "--rtps-protection needs a value"; rtps_protection=$2; shift 2 ;;
    --jobs) (($# >= 2)) || die "--jobs needs a value"; jobs=$2; shift 2 ;;
    --force) force=1; shift ;;
    --anonymous-subjects) anonymous=1; shift ;;
    --) shift; positional+=("$@"); break ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
((${#positional[@]} == 2)) || { usage >&2; exit 2; }
n=${positional[0]}
dir=${positional[1]}

[[ $n =~ ^[1-9][0-9]*$ ]] || die "N must be a positive integer, got '$n'"
[[ $days =~ ^[1-9][0-9]*$ ]] || die "--days must be a positive integer, got '$days'"
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "--jobs must be a positive integer, got '$jobs'"
[[ $org =~ ^[A-Za-z0-9._-]+$ ]] || die "--org may hold only letters, digits, '.', '_' and '-', got '$org'"
case $rtps_protection in NONE|SIGN|ENCRYPT) ;; *) die "--rtps-protection must be NONE, SIGN or ENCRYPT" ;; esac
command -v openssl >/dev/null || die "openssl not found"

mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
ca_dir=$dir/ca

names=(world observer)
for ((i = 1; i <= n; i++)); do names+=("agent_$i"); done
for r in "${revoke[@]}"; do
  [[ -f $dir/$r/cert.pem ]] || die "--revoke $r: no such identity in $dir"
done

if ((force)); then
  rm -rf "$ca_dir" "$dir"/identity_ca.* "$dir"/permissions_ca.* "$dir"/governance.* \
         "$dir"/world "$dir"/observer "$dir"/agent_*
fi

# ---- topic grants: the only place that says who may read and write what ----------------------
# Exact names only: the plugin matches with fnmatch(), whose '*' also matches '/', and a prefix
# pattern like agent_1* would also grant agent_10.
sensor() { echo "rt/shoal/agent_$1/sensor"; }
cmd() { echo "rt/shoal/agent_$1/cmd"; }
debug() { echo "rt/shoal/agent_$1/debug"; }
readonly WORLD_TOPICS=(rt/shoal/world/state rt/shoal/world/run rt/shoal/world/end)

# grants NAME -> lines "publish TOPIC" / "subscribe TOPIC"
grants() {
  local name=$1 i
  case $name in
    world)
      for ((i = 1; i <= n; i++)); do echo "publish $(sensor $i)"; done
      for t in "${WORLD_TOPICS[@]}"; do echo "publish $t"; done
      for ((i = 1; i <= n; i++)); do echo "subscribe $(cmd $i)"; done ;;
    observer)
      for t in "${WORLD_TOPICS[@]}"; do echo "subscribe $t"; done
      for ((i = 1; i <= n; i++)); do echo "subscribe $(debug $i)"; done ;;
    agent_*)
      i=${name#agent_}
      echo "publish $(cmd $i)"
      echo "publish $(debug $i)"
      echo "subscribe $(sensor $i)" ;;
  esac
}

# The common name of identity NAME: NAME itself, or with --anonymous-subjects a keyed hash that
# says nothing about the role to whoever lacks ca/subject.key (the CAs keep their names).
subject_cn() {
  if ((anonymous)) && [[ $1 != *_ca ]]; then
    echo "p$(printf '%s' "$1" | openssl dgst -sha256 -hmac "$(<"$ca_dir/subject.key")" -r | cut -c1-16)"
  else
    echo "$1"
  fi
}
subject_rfc2253() { echo "CN=$(subject_cn "$1"),O=$org"; }   # most specific first, as RFC 2253 prints it
subject_openssl() { echo "/O=$org/CN=$(subject_cn "$1")"; }  # the same name in openssl's -subj syntax

# ---- CAs ---------------------------------------------------------------------------------------
write_openssl_config() {
  cat >"$ca_dir/openssl.cnf" <<EOF
# Written by $SCRIPT_NAME. Used for the CAs, the identities and the CRL of $dir.
[ ca ]
default_ca = identity_ca

[ identity_ca ]
database         = $ca_dir/index.txt
crlnumber        = $ca_dir/crlnumber
certificate      = $dir/identity_ca.cert.pem
private_key      = $ca_dir/identity_ca.key.pem
default_md       = sha256
default_crl_days = $days
crl_extensions   = crl_ext

[ crl_ext ]
authorityKeyIdentifier = keyid:always

[ req ]
distinguished_name = req_dn
[ req_dn ]

[ identity_ca_ext ]
basicConstraints     = critical, CA:true, pathlen:0
keyUsage             = critical, keyCertSign, cRLSign
subjectKeyIdentifier = hash

[ permissions_ca_ext ]
# Signs documents, never certificates: no keyCertSign.
basicConstraints     = critical, CA:true, pathlen:0
keyUsage             = critical, digitalSignature
subjectKeyIdentifier = hash

[ identity_ext ]
basicConstraints       = critical, CA:false
keyUsage               = critical, digitalSignature, keyAgreement
subjectKeyIdentifier   = hash
authorityKeyIdentifier = keyid
EOF
}

make_ca() {  # make_ca NAME EXTENSIONS
  local name=$1 ext=$2
  [[ -f $dir/$name.cert.pem && -f $ca_dir/$name.key.pem ]] && return 0
  openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
    -config "$ca_dir/openssl.cnf" -extensions "$ext" -days "$days" \
    -subj "$(subject_openssl "$name")" \
    -keyout "$ca_dir/$name.key.pem" -out "$dir/$name.cert.pem" 2>"$ca_dir/$name.log" \
    || { cat "$ca_dir/$name.log" >&2; die "cannot make $name"; }
  rm -f "$ca_dir/$name.log"
  chmod 600 "$ca_dir/$name.key.pem"
}

mkdir -p "$ca_dir"
chmod 700 "$ca_dir"
if ((anonymous)) && [[ ! -f $ca_dir/subject.key ]]; then
  (umask 077 && openssl rand -hex 32 >"$ca_dir/subject.key")
fi
write_openssl_config
[[ -f $ca_dir/index.txt ]] || : >"$ca_dir/index.txt"
[[ -f $ca_dir/crlnumber ]] || echo 1000 >"$ca_dir/crlnumber"
make_ca identity_ca identity_ca_ext
make_ca permissions_ca permissions_ca_ext

# Validity of the documents is fixed once, so re-running does not change (and re-sign) them.
if [[ ! -f $ca_dir/validity ]]; then
  { date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S; date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S; } >"$ca_dir/validity"
fi
{ read -r not_before; read -r not_after; } <"$ca_dir/validity"

identity_ca_sum=$(sha256sum <"$dir/identity_ca.cert.pem" | cut -c1-64)
issued_stamp=$identity_ca_sum$( ((anonymous)) && echo " anonymous-subjects" || true)
permissions_ca_sum=$(sha256sum <"$dir/permissions_ca.cert.pem" | cut -c1-64)

# ---- documents ---------------------------------------------------------------------------------
write_governance() {
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by $SCRIPT_NAME: shoal domain rules. Every topic is access-controlled and encrypted:
     /dev/shm segments are world-readable, so plaintext would leak on one host. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>$DOMAIN_MIN</min><max>$DOMAIN_MAX</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>$rtps_protection</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
}

grant_name() { subject_cn "$1"; }  # the permissions document travels in the handshake too

write_permissions() {  # write_permissions NAME
  local name=$1 kind topic
  local -a pub=() sub=()
  while read -r kind topic; do
    [[ $topic == *[][*?\\]* ]] && die "topic '$topic' holds an fnmatch wildcard"
    if [[ $kind == publish ]]; then pub+=("$topic"); else sub+=("$topic"); fi
  done < <(grants "$name")
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by $SCRIPT_NAME: what $(grant_name "$name") may do. Exact topic names, everything else denied. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$(grant_name "$name")">
      <subject_name>$(subject_rfc2253 "$name")</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>$DOMAIN_MIN</min><max>$DOMAIN_MAX</max></id_range>
        </domains>
EOF
  if ((${#pub[@]})); then
    echo "        <publish>"; echo "          <topics>"
    printf '            <topic>%s</topic>\n' "${pub[@]}"
    echo "          </topics>"; echo "        </publish>"
  fi
  if ((${#sub[@]})); then
    echo "        <subscribe>"; echo "          <topics>"
    printf '            <topic>%s</topic>\n' "${sub[@]}"
    echo "          </topics>"; echo "        </subscribe>"
  fi
  cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

# sign_document XML P7S STAMP: S/MIME-sign XML with the Permissions CA unless STAMP says it is done.
sign_document() {
  local xml=$1 p7s=$2 stamp=$3 want
  want="$permissions_ca_sum $(sha256sum <"$xml" | cut -c1-64)"
  [[ -f $p7s && -f $stamp && $(<"$stamp") == "$want" ]] && return 0
  openssl smime -sign -text -in "$xml" -out "$p7s.tmp" \
    -signer "$dir/permissions_ca.cert.pem" -inkey "$ca_dir/permissions_ca.key.pem" \
    && mv "$p7s.tmp" "$p7s" && echo "$want" >"$stamp"
}

# replace_if_changed NEW OLD: keep OLD's timestamp and content when nothing changed.
replace_if_changed() {
  if [[ -f $2 ]] && cmp -s "$1" "$2"; then rm -f "$1"; else mv "$1" "$2"; fi
}

# make_identity NAME: key and certificate (once), permissions document (when changed).
make_identity() {
  local name=$1 d=$dir/$1
  mkdir -p "$d"
  if ! [[ -f $d/cert.pem && -f $d/key.pem && -f $d/.issued_by && $(<"$d/.issued_by") == "$issued_stamp" ]]; then
    openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
      -config "$ca_dir/openssl.cnf" -extensions identity_ext -days "$days" \
      -subj "$(subject_openssl "$name")" \
      -CA "$dir/identity_ca.cert.pem" -CAkey "$ca_dir/identity_ca.key.pem" \
      -keyout "$d/key.pem" -out "$d/cert.pem" 2>"$d/.openssl.log" \
      || { cat "$d/.openssl.log" >&2; return 1; }
    chmod 600 "$d/key.pem"
    echo "$issued_stamp" >"$d/.issued_by"
    rm -f "$d/.openssl.log"
  fi
  write_permissions "$name" >"$d/permissions.xml.new"
  replace_if_changed "$d/permissions.xml.new" "$d/permissions.xml"
  sign_document "$d/permissions.xml" "$d/permissions.p7s" "$d/.signed_by"
}

write_governance >"$dir/governance.xml.new"
replace_if_changed "$dir/governance.xml.new" "$dir/governance.xml"
sign_document "$dir/governance.xml" "$dir/governance.p7s" "$ca_dir/governance.signed_by"

# Identities in parallel: openssl is single-threaded and N may be hundreds.
failed=0
running=0
for name in "${names[@]}"; do
  make_identity "$name" &
  if ((++running >= jobs)); then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || failed=1
  running=$((running - 1))
done
((failed == 0)) || die "some identities could not be made (see messages above)"

# ---- revocation --------------------------------------------------------------------------------
crl_changed=0
for r in "${revoke[@]}"; do
  serial=$(openssl x509 -in "$dir/$r/cert.pem" -noout -serial | cut -d= -f2)
  if ! grep -q "^R.*[[:space:]]$serial[[:space:]]" "$ca_dir/index.txt"; then
    openssl ca -config "$ca_dir/openssl.cnf" -revoke "$dir/$r/cert.pem" -crl_reason keyCompromise \
      2>"$ca_dir/revoke.log" || { cat "$ca_dir/revoke.log" >&2; die "cannot revoke $r"; }
    rm -f "$ca_dir/revoke.log"
    crl_changed=1
  fi
done
crl_stamp="$identity_ca_sum $(sha256sum <"$ca_dir/index.txt" | cut -c1-64)"
if ((crl_changed)) || [[ ! -f $dir/identity_ca.crl.pem || ! -f $ca_dir/crl.stamp || $(<"$ca_dir/crl.stamp") != "$crl_stamp" ]]; then
  openssl ca -config "$ca_dir/openssl.cnf" -gencrl -out "$dir/identity_ca.crl.pem" 2>"$ca_dir/crl.log" \
    || { cat "$ca_dir/crl.log" >&2; die "cannot make the CRL"; }
  rm -f "$ca_dir/crl.log"
  echo "$crl_stamp" >"$ca_dir/crl.stamp"
fi

# Identities above N from an earlier, larger run stay valid (same CA) but are not part of this one.
extra=()
for d in "$dir"/agent_*; do
  [[ -d $d ]] || continue
  i=${d##*/agent_}
  [[ $i =~ ^[0-9]+$ ]] && ((i > n)) && extra+=("agent_$i")
done
if ((${#extra[@]})); then
  echo "$SCRIPT_NAME: note: ${#extra[@]} identities above N=$n remain in $dir (revoke them with --revoke if retired)" >&2
fi

echo "$SCRIPT_NAME: credentials for world, observer and agent_1..agent_$n in $dir"
