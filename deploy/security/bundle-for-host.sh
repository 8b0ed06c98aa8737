#!/usr/bin/env bash
# bundle-for-host.sh [--peer-certificates] DIR OUT IDENTITY...: the part of a credentials directory
# one host needs, as a directory OUT (give it to that host's launch-host.sh --secure OUT). It holds
# the public CA certificates, the CRL, the signed governance and the listed identities (world,
# observer, agent_<id>, or ranges like agent_1-7) -- never DIR/ca/ (the CA keys) nor other hosts' keys.
# --peer-certificates adds every agent's certificate (public) as OUT/peers/agent_<id>.cert.pem: the
# world needs them to refuse a robot whose certificate is revoked while the run goes on.
# OUT must not exist or be empty: a bundle never keeps identities from an earlier one.
set -euo pipefail
die() { echo "bundle-for-host: $*" >&2; exit 2; }
[[ ${1:-} == -h || ${1:-} == --help ]] && { sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0; }
peers=0
[[ ${1:-} == --peer-certificates ]] && { peers=1; shift; }
(($# >= 3)) || { sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
dir=$1 out=$2
shift 2
for f in identity_ca.cert.pem permissions_ca.cert.pem governance.p7s; do
  [[ -f $dir/$f ]] || die "$dir/$f missing: is $dir made by make-credentials.sh?"
done

identities=()
for spec in "$@"; do
  if [[ $spec =~ ^agent_([0-9]+)-([0-9]+)$ ]]; then
    for ((i = BASH_REMATCH[1]; i <= BASH_REMATCH[2]; i++)); do identities+=("agent_$i"); done
  else
    identities+=("$spec")
  fi
done
for id in "${identities[@]}"; do
  [[ $id =~ ^(world|observer|agent_[0-9]+)$ ]] || die "'$id' is not world, observer or agent_<id>"
  [[ -f $dir/$id/cert.pem && -f $dir/$id/key.pem && -f $dir/$id/permissions.p7s ]] || die "$dir/$id is incomplete"
done

if [[ -e $out && ! -d $out ]]; then
  die "$out exists and is not a directory"
elif [[ -d $out && -n $(ls -A "$out") ]]; then
  die "$out is not empty: give a fresh directory (a bundle holds only the identities listed)"
fi
(umask 077 && mkdir -p "$out")
cp "$dir/identity_ca.cert.pem" "$dir/permissions_ca.cert.pem" "$dir/governance.p7s" "$out/"
[[ -f $dir/identity_ca.crl.pem ]] && cp "$dir/identity_ca.crl.pem" "$out/"
for id in "${identities[@]}"; do
  mkdir -p "$out/$id"
  cp "$dir/$id/cert.pem" "$dir/$id/permissions.p7s" "$out/$id/"
  install -m 600 "$dir/$id/key.pem" "$out/$id/key.pem"
done
if ((peers)); then
  mkdir -p "$out/peers"
  for cert in "$dir"/agent_*/cert.pem; do
    [[ -f $cert ]] || continue
    name=${cert%/cert.pem}
    cp "$cert" "$out/peers/${name##*/}.cert.pem"
  done
fi
chmod 700 "$out"
echo "bundle-for-host: ${#identities[@]} identities in $out (no CA keys)"
