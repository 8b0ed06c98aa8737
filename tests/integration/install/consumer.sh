#!/usr/bin/env bash
# `cmake --install` into a temporary prefix gives a usable CMake package: the
# programs, headers under include/shoal/, share/shoal/ and shoalConfig.cmake;
# a tiny project of someone else's (consumer/) finds it with find_package(shoal),
# links shoal::agent and steps a controller on a hand-made SensorView (its
# checks of the command decide the exit code). A version the package is not
# compatible with is refused.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
[[ -n ${SHOAL_BUILD:-} && -f $SHOAL_BUILD/CMakeCache.txt ]] || shoal_fail "SHOAL_BUILD is not a configured build tree"

version=$(sed -n 's/^project(shoal VERSION \([0-9.]*\).*/\1/p' "$SHOAL_SOURCE/CMakeLists.txt")
dir=$(shoal_test_dir install_consumer)
prefix=$dir/prefix
cmake --install "$SHOAL_BUILD" --prefix "$prefix" > "$dir/install.log" 2>&1 \
  || { tail -20 "$dir/install.log" >&2; shoal_fail "cmake --install failed"; }

libdir=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:PATH=//p' "$SHOAL_BUILD/CMakeCache.txt")
for f in bin/shoal-sim bin/shoal-agent bin/shoal-world bin/shoal-observer bin/shoal-study bin/shoal-plot bin/shoal-binn \
         include/shoal/agent/controller.hpp include/shoal/contract/sensor_view.hpp include/shoal/world/world.hpp \
         include/shoal/observer/metrics.hpp "$libdir/cmake/shoal/shoalConfig.cmake" \
         "$libdir/cmake/shoal/shoalConfigVersion.cmake" "$libdir/cmake/shoal/shoalTargets.cmake" \
         share/shoal/qos/shoal.xml share/shoal/scenarios/static.yaml share/shoal/params/default.yaml \
         share/shoal/deploy/launch-local.sh share/shoal/deploy/lib/processes.sh share/shoal/deploy/hosts/launch-host.sh; do
  [[ -e $prefix/$f ]] || shoal_fail "the installed tree has no $f"
done
# Test rigs and benchmarks are not installed.
[[ -e $prefix/bin/shoal-fault-agent || -e $prefix/bin/shoal-dds-harness ]] && shoal_fail "test rigs were installed"
"$prefix/bin/shoal-sim" --version | grep -q '^shoal-sim ' || shoal_fail "the installed shoal-sim has no --version"

consumer_src=$SHOAL_SOURCE/tests/integration/install/consumer
cmake -S "$consumer_src" -B "$dir/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$dir/consumer-configure.log" 2>&1 \
  || { cat "$dir/consumer-configure.log" >&2; shoal_fail "the consumer project does not configure against $prefix"; }
cmake --build "$dir/consumer" > "$dir/consumer-build.log" 2>&1 \
  || { tail -30 "$dir/consumer-build.log" >&2; shoal_fail "the consumer project does not build against $prefix"; }
# It compiled against the installed headers, not shoal's sources.
grep -q -- "-I$prefix/include\|-isystem $prefix/include" "$dir/consumer/compile_commands.json" \
  || shoal_fail "the consumer does not use $prefix/include"
grep -qF "$SHOAL_SOURCE/agent" "$dir/consumer/compile_commands.json" && shoal_fail "the consumer compiled against the source tree"
"$dir/consumer/step_controller" || shoal_fail "the controller's command is not sane (step_controller exited $?)"

if cmake -S "$consumer_src" -B "$dir/consumer-too-new" -DCMAKE_PREFIX_PATH="$prefix" -DSHOAL_WANTED=1.0 \
     > "$dir/consumer-too-new.log" 2>&1; then
  shoal_fail "find_package(shoal 1.0) accepted the installed shoal $version"
fi
# The message is split over lines; "requested version" and the version seen are enough.
grep -q 'requested version "1.0"' "$dir/consumer-too-new.log" && grep -q "shoalConfig.cmake, version: $version" "$dir/consumer-too-new.log" \
  || shoal_fail "find_package(shoal 1.0) failed for another reason: $(grep -A4 'CMake Error' "$dir/consumer-too-new.log")"
rm -rf "$dir"
shoal_pass "installed into a temporary prefix; a find_package(shoal) project stepped shoal::agent's controller"
