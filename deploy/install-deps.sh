#!/usr/bin/env bash
# Installs the Debian packages shoal needs that are missing, and nothing else.
# Does nothing (and needs no network) when everything is already installed.
#   deploy/install-deps.sh          everything: build, tests, benchmarks, fuzzing, viz tests
#   deploy/install-deps.sh --demo   only what deploy/demo.sh builds and runs
set -euo pipefail

# What building shoal-world, shoal-agent and shoal-observer and one
# launch-local.sh run need.
demo_packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libssl-dev
  libfastrtps-dev libfastcdr-dev fastddsgen
  libnlopt-dev  # configuring the tree finds it (shoal-study calibrate)
  procps jq
)
packages=(
  "${demo_packages[@]}"
  libgtest-dev libgmock-dev libbenchmark-dev
  fastdds-tools
  openssl iproute2 python3 bc librsvg2-bin linux-perf
  gdb  # backtraces of crashed or hung processes (deploy/lib/crash_capture.sh)
  clang libclang-rt-14-dev
  chromium
  nodejs
)
case ${1:-} in
  -h|--help) sed -n '2,5p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --demo) packages=("${demo_packages[@]}") ;;
  "") ;;
  *) echo "Usage: install-deps.sh [--demo]" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# npm ships inside some nodejs builds (e.g. NodeSource's), as its own package in Debian's.
if ! command -v npm >/dev/null 2>&1 && ! printf '%s\n' "${missing[@]}" | grep -qx nodejs; then
  missing+=(npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=sudo
  else
    echo "install-deps: run as root (apt-get install ${missing[*]})" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
