#!/usr/bin/env bash
# Sets up this host's share of a swarm manifest as systemd services: writes
# ROOT/etc/shoal/shoal.env (domain, discovery profile, security bundle,
# scenario) and ROOT/etc/shoal/qos.xml (the manifest's discovery profile), then
# names the units to enable: shoal-world, shoal-observer and one
# shoal-agent@ID per agent the host runs. With --enable (and ROOT /) it
# enables and starts them.
#
#   deploy/systemd/install-units.sh --manifest F --host NAME [--root DIR] [--enable] [--bin DIR]
#
# The units themselves come with the package (lib/systemd/system); the user
# they run as from lib/sysusers.d/shoal.conf (systemd-sysusers).
# Exit code: 0 done, 2 bad arguments or manifest (file:line: field: reason), 1 otherwise.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../lib/processes.sh"

usage() { sed -n '2,/^[^#]/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die_usage() { echo "install-units: $*" >&2; exit 2; }

manifest="" host="" root=/ enable=0
while (($#)); do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --manifest) manifest=${2:?--manifest needs a file}; shift ;;
    --host) host=${2:?--host needs a name}; shift ;;
    --root) root=${2:?--root needs a directory}; shift ;;
    --enable) enable=1 ;;
    --bin) SHOAL_BIN=${2:?--bin needs a directory}; shift ;;
    *) die_usage "unknown argument $1 (see --help)" ;;
  esac
  shift
done
[[ -n $manifest && -n $host ]] || die_usage "--manifest F and --host NAME are required"
[[ -x $SHOAL_BIN/shoal-manifest ]] || die_usage "$SHOAL_BIN/shoal-manifest not found (give --bin)"
((enable == 0)) || [[ $root == / ]] || die_usage "--enable needs --root / (systemctl acts on this system)"

share=$("$SHOAL_BIN/shoal-manifest" host "$manifest" "$host") || exit 2
declare -A m=()
while IFS='=' read -r key value; do m[$key]=$value; done <<<"$share"

etc=$root/etc/shoal
mkdir -p "$etc" || exit 1
profile_args=()
case ${m[discovery]} in
  server) profile_args=(--server "${m[server_address]}") ;;
  peers)
    profile_args=(--peers "${m[peers]}")
    ((m[max_per_host] > 64)) && profile_args+=(--max-per-host "${m[max_per_host]}") ;;
esac
"$here/../hosts/make-profile.sh" "${m[discovery]}" "$etc/qos.xml" "${profile_args[@]}" > /dev/null || exit 1

{
  echo "# Written by install-units.sh from $manifest, host ${m[name]} (${m[address]}): roles ${m[roles]}."
  echo "SHOAL_DOMAIN=${m[domain]}"
  echo "SHOAL_QOS=/etc/shoal/qos.xml"
  echo "SHOAL_SECURE_ARGS=${m[security]:+--secure ${m[security]}}"
  echo "SHOAL_SCENARIO=${m[scenario]}"
  echo "SHOAL_RUN_DIR=/var/lib/shoal/run"
  echo "SHOAL_AGENT_ARGS="
  echo "SHOAL_WORLD_ARGS=--start-timeout 120"
  echo "SHOAL_OBSERVER_ARGS="
} > "$etc/shoal.env" || exit 1

units=()
[[ ,${m[roles]}, == *,world,* ]] && units+=(shoal-world.service)
[[ ,${m[roles]}, == *,observer,* ]] && units+=(shoal-observer.service)
IFS=, read -r -a agents <<<"${m[agents]}"
for id in "${agents[@]}"; do units+=("shoal-agent@$id.service"); done
[[ ,${m[roles]}, == *,server,* ]] && shoal_log "host ${m[name]} also runs the discovery server: fast-discovery-server -i 0 -l ${m[server_address]%%:*} -p ${m[server_address]##*:}"
((${#units[@]})) || die_usage "host ${m[name]} runs no shoal process"
shoal_log "wrote $etc/shoal.env and $etc/qos.xml; units: ${units[*]}"
printf '%s\n' "${units[@]}"
if ((enable)); then
  systemctl enable --now "${units[@]}" || exit 1
fi
exit 0
