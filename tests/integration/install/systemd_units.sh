#!/usr/bin/env bash
# The systemd units as installed (cmake --install into a temporary prefix):
# systemd-analyze verify accepts them (when systemd-analyze is there; the
# units are never started here: no systemd runs as PID 1 in CI), their keys
# are the ones the deployment relies on (agents Restart=on-failure, world and
# observer never restarted, every unit reads the environment file, which
# defines every variable they use), and install-units.sh writes a host's
# environment file and unit list from a swarm manifest.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
[[ -n ${SHOAL_BUILD:-} && -f $SHOAL_BUILD/CMakeCache.txt ]] || shoal_fail "SHOAL_BUILD is not a configured build tree"
shoal_require_bins shoal-manifest

dir=$(shoal_test_dir install_systemd)
prefix=$dir/usr
cmake --install "$SHOAL_BUILD" --prefix "$prefix" --component runtime > "$dir/install.log" 2>&1 \
  || { tail -20 "$dir/install.log" >&2; shoal_fail "cmake --install --component runtime failed"; }
units=$prefix/lib/systemd/system
for u in shoal-agent@.service shoal-world.service shoal-observer.service; do
  [[ -f $units/$u ]] || shoal_fail "no $u installed under $units"
done
[[ -f $prefix/lib/sysusers.d/shoal.conf ]] || shoal_fail "no sysusers.d/shoal.conf installed"
[[ -f $prefix/share/doc/shoal/install.md ]] || shoal_fail "the units' Documentation= (share/doc/shoal/install.md) is not installed"
env_template=$prefix/share/shoal/deploy/systemd/shoal.env
[[ -f $env_template ]] || shoal_fail "no shoal.env template installed"

# Keys, read as systemd would (KEY=VALUE lines of a section).
key() { sed -n "/^\[$2\]/,/^\[/{s/^$3=//p}" "$units/$1"; }
for u in shoal-agent@.service shoal-world.service shoal-observer.service; do
  [[ $(key "$u" Service EnvironmentFile) == /etc/shoal/shoal.env ]] || shoal_fail "$u does not read /etc/shoal/shoal.env"
  exec_start=$(key "$u" Service ExecStart)
  program=${exec_start%% *}
  [[ $program == "$prefix/bin/shoal-"* && -x $program ]] || shoal_fail "$u runs $program, not a program under $prefix/bin"
  for var in $(grep -o '\${\?SHOAL_[A-Z_]*' <<<"$exec_start" | tr -d '${' | sort -u); do
    grep -q "^$var=" "$env_template" || shoal_fail "$u uses \$$var, which shoal.env does not define"
  done
  [[ $(key "$u" Install WantedBy) == multi-user.target ]] || shoal_fail "$u is not wanted by multi-user.target"
done
[[ $(key shoal-agent@.service Service Restart) == on-failure ]] || shoal_fail "agents are not Restart=on-failure"
grep -q -- '--id %i' <<<"$(key shoal-agent@.service Service ExecStart)" || shoal_fail "shoal-agent@ does not pass its instance as --id"
for u in shoal-world.service shoal-observer.service; do
  [[ $(key "$u" Service Restart) == no ]] || shoal_fail "$u restarts (a second start would write over the run)"
done

if command -v systemd-analyze > /dev/null; then
  # The instance shoal-agent@3 from its template; warnings about the missing
  # environment file and user (this machine is not a robot) are not failures.
  cp "$units/shoal-agent@.service" "$dir/shoal-agent@.service"
  (cd "$dir" && SYSTEMD_LOG_LEVEL=notice systemd-analyze verify "$units/shoal-world.service" "$units/shoal-observer.service" \
      "$dir/shoal-agent@3.service") > "$dir/verify.log" 2>&1
  rc=$?
  if ((rc != 0)) || grep -qi "unknown key\|unknown section\|invalid\|failed to parse\|bad-setting" "$dir/verify.log"; then
    cat "$dir/verify.log" >&2
    shoal_fail "systemd-analyze verify refused the units (exit $rc)"
  fi
  verified="systemd-analyze verify passed"
else
  verified="systemd-analyze not installed: keys checked only"
fi

# install-units.sh from a manifest: host h2 runs agents 1-7 over unicast peers.
cat > "$dir/swarm.yaml" <<YAML
domain: 9
scenario: $prefix/share/shoal/scenarios/static.yaml
discovery: {mode: peers}
hosts:
  - {name: h1, address: 10.9.0.1, roles: [world, observer]}
  - {name: h2, address: 10.9.0.2, roles: [agents], agents: 1-7}
  - {name: h3, address: 10.9.0.3, roles: [agents], agents: 8-13}
YAML
out=$(SHOAL_BIN=$prefix/bin "$prefix/share/shoal/deploy/systemd/install-units.sh" --manifest "$dir/swarm.yaml" --host h2 \
        --root "$dir/root" 2> "$dir/install-units.log") || { cat "$dir/install-units.log" >&2; shoal_fail "install-units.sh failed"; }
want=$(printf 'shoal-agent@%s.service\n' 1 2 3 4 5 6 7)
[[ $out == "$want" ]] || shoal_fail "install-units.sh named units '$out', want agents 1-7"
env=$dir/root/etc/shoal/shoal.env
grep -qx 'SHOAL_DOMAIN=9' "$env" || shoal_fail "shoal.env has no SHOAL_DOMAIN=9"
grep -qx 'SHOAL_QOS=/etc/shoal/qos.xml' "$env" || shoal_fail "shoal.env does not point at /etc/shoal/qos.xml"
grep -qx 'SHOAL_SECURE_ARGS=' "$env" || shoal_fail "shoal.env asks for security the manifest does not give"
grep -q '10.9.0.3' "$dir/root/etc/shoal/qos.xml" || shoal_fail "the peers profile does not list host h3"
# A host the manifest does not have is refused with file:line: field: reason, exit 2.
SHOAL_BIN=$prefix/bin "$prefix/share/shoal/deploy/systemd/install-units.sh" --manifest "$dir/swarm.yaml" --host h9 \
  --root "$dir/root" > /dev/null 2> "$dir/unknown-host.log"
rc=$?
((rc == 2)) || shoal_fail "install-units.sh --host h9 exited $rc, want 2"
grep -q "^$dir/swarm.yaml:4: hosts: no host named 'h9' (hosts: h1, h2, h3)$" "$dir/unknown-host.log" \
  || shoal_fail "unknown host message: $(cat "$dir/unknown-host.log")"
rm -rf "$dir"
shoal_pass "systemd units: keys checked, $verified; install-units.sh wrote host h2's share"
