#!/usr/bin/env bash
# `cpack -G DEB` makes the runtime (shoal) and development (shoal-dev)
# packages; unpacked with dpkg-deb -x into a temporary root (no dpkg database,
# nothing of the source tree on the way), the packaged programs run: shoal-sim
# on the shipped static scenario, and a 13-agent distributed run started by the
# shipped launch-local.sh, its programs, QoS profile and scenario all from the
# unpacked tree. The distributed run is the static scenario cut to 15 s so the
# test stays short; the full scenarios are the dds tests' business.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
trap shoal_on_exit EXIT
[[ -n ${SHOAL_BUILD:-} && -f $SHOAL_BUILD/CPackConfig.cmake ]] || shoal_fail "SHOAL_BUILD has no CPackConfig.cmake"
command -v dpkg-deb > /dev/null || shoal_fail "dpkg-deb not found"

dir=$(shoal_test_dir install_deb)
version=$(sed -n 's/^project(shoal VERSION \([0-9.]*\).*/\1/p' "$SHOAL_SOURCE/CMakeLists.txt")
(cd "$SHOAL_BUILD" && cpack -G DEB -B "$dir/packages") > "$dir/cpack.log" 2>&1 \
  || { tail -30 "$dir/cpack.log" >&2; shoal_fail "cpack -G DEB failed"; }
runtime_deb=$(ls "$dir"/packages/shoal_"$version"-*.deb 2>/dev/null)
dev_deb=$(ls "$dir"/packages/shoal-dev_"$version"-*.deb 2>/dev/null)
[[ -f $runtime_deb && -f $dev_deb ]] || shoal_fail "expected shoal_$version-*.deb and shoal-dev_$version-*.deb, got: $(ls "$dir/packages")"

# Control fields: names, version, and library dependencies found by dpkg-shlibdeps.
[[ $(dpkg-deb -f "$runtime_deb" Package) == shoal ]] || shoal_fail "runtime package is not named shoal"
[[ $(dpkg-deb -f "$dev_deb" Package) == shoal-dev ]] || shoal_fail "dev package is not named shoal-dev"
[[ $(dpkg-deb -f "$runtime_deb" Version) == "$version"-* ]] || shoal_fail "runtime version $(dpkg-deb -f "$runtime_deb" Version)"
depends=$(dpkg-deb -f "$runtime_deb" Depends)
grep -q "libfastrtps" <<<"$depends" || shoal_fail "shoal does not depend on Fast DDS: $depends"
# Each file in one package only: the runtime has programs and share/, the dev package the rest.
runtime_files=$(dpkg-deb -c "$runtime_deb") && dev_files=$(dpkg-deb -c "$dev_deb") || shoal_fail "dpkg-deb -c failed"
grep -q '/usr/include/' <<<"$runtime_files" && shoal_fail "the runtime package ships headers"
grep -q '/usr/bin/' <<<"$dev_files" && shoal_fail "the dev package ships programs"
grep -q 'usr/lib/.*cmake/shoal/shoalConfig.cmake$' <<<"$dev_files" || shoal_fail "shoal-dev has no shoalConfig.cmake"
grep -q 'usr/include/shoal/agent/controller.hpp$' <<<"$dev_files" || shoal_fail "shoal-dev has no headers"
grep -q 'usr/share/doc/shoal/LICENSE$' <<<"$runtime_files" || shoal_fail "shoal ships no LICENSE"
grep -q 'usr/lib/systemd/system/shoal-agent@.service$' <<<"$runtime_files" || shoal_fail "shoal ships no systemd units"

root=$dir/root
dpkg-deb -x "$runtime_deb" "$root" && dpkg-deb -x "$dev_deb" "$root" || shoal_fail "dpkg-deb -x failed"
# From here on nothing may come from the source or build tree.
unset SHOAL_BIN SHOAL_SOURCE SHOAL_BUILD
run_env=(env -u SHOAL_BIN -u SHOAL_SOURCE -u SHOAL_BUILD -u FASTDDS_DEFAULT_PROFILES_FILE "PATH=$root/usr/bin:/usr/bin:/bin")
mkdir -p "$dir/work" && cd "$dir/work" || exit 1

"${run_env[@]}" shoal-sim --version | grep -q "^shoal-sim $version" || shoal_fail "the packaged shoal-sim --version"
"${run_env[@]}" shoal-sim --scenario "$root/usr/share/shoal/scenarios/static.yaml" --out "$dir/sim" > "$dir/sim.log" 2>&1 \
  || { tail -20 "$dir/sim.log" >&2; shoal_fail "the packaged shoal-sim failed on the shipped static scenario"; }
jq -e '.complete == true and .success == true' "$dir/sim/summary.json" > /dev/null \
  || shoal_fail "the packaged shoal-sim's static run did not succeed: $(jq -c . "$dir/sim/summary.json")"

# The distributed run: the shipped scenario with a shorter t_max, the shipped launcher.
sed 's/^t_max: .*/t_max: 15            # cut for this test [s]/' "$root/usr/share/shoal/scenarios/static.yaml" > "$dir/static-15s.yaml"
grep -q '^t_max: 15 ' "$dir/static-15s.yaml" || shoal_fail "could not cut t_max of the static scenario"
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
run=$dir/dist
"${run_env[@]}" "$root/usr/share/shoal/deploy/launch-local.sh" "$dir/static-15s.yaml" --out "$run" --domain "$domain" \
  > "$dir/launch.log" 2>&1 &
launcher=$!
shoal_track "$launcher"
shoal_track_pidfile "$run/logs/pids"
wait "$launcher"
rc=$?
shoal_assert_no_leftovers "$domain"
((rc == 0)) || { tail -20 "$dir/launch.log" >&2; shoal_fail "the packaged launch-local.sh exited $rc (logs in $run/logs)"; }
agent_logs=$(ls "$run"/logs/agent-*.log | wc -l)
((agent_logs == 13)) || shoal_fail "$agent_logs agent logs, want 13"
# The launcher took its programs from the unpacked root; they found their QoS
# profile there too (no --qos, no FASTDDS_DEFAULT_PROFILES_FILE: a program
# loads <its dir>/../share/shoal/qos/shoal.xml or fails).
grep -q "programs in $root/usr/bin\$" "$dir/launch.log" \
  || shoal_fail "launch-local.sh did not run the unpacked programs: $(grep 'programs in' "$dir/launch.log")"
steps=$(jq -r .steps "$run/summary.json")
world_steps=$(jq -r .steps "$run/world.json")
((steps > 0 && steps <= 150)) || shoal_fail "the observer recorded $steps steps of a 15 s run at 0.1 s"
[[ $steps == "$world_steps" ]] || shoal_fail "the observer recorded $steps steps, the world simulated $world_steps"
rows=$(($(wc -l < "$run/trajectories.csv") - 1))
((rows == steps * 13)) || shoal_fail "trajectories.csv has $rows rows, want $steps x 13"
jq -e '.complete == true' "$run/summary.json" > /dev/null || shoal_fail "the distributed run is incomplete"
cd / && rm -rf "$dir"
shoal_pass "shoal_$version and shoal-dev_$version: shoal-sim and a 13-agent distributed run ($steps steps) from the unpacked packages"
