#!/usr/bin/env bash
# pipeflow set-up: installs the missing Debian 12 packages (as root, no
# prompts), builds in ./build, then either runs the default scene or the whole
# test suite. Safe to run again: it installs and rebuilds only what is missing.
#   bash scripts/setup.sh run    # set up, build, run the default scene
#   bash scripts/setup.sh test   # set up, build, run the quick label (what CI runs; slow and long on demand)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-run}
case "$mode" in run|test|build) ;; *) echo "usage: $0 run|test|build" >&2; exit 2 ;; esac

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libvtk9-dev libosmesa6-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libopenmpi-dev openmpi-bin
  libgtest-dev libbenchmark-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "pipeflow needs these Debian packages: ${missing[*]}" >&2
    echo "run this script as root, or: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "== installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
echo "== building (build/, Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPIPEFLOW_WERROR=ON >/dev/null
cmake --build build -j"$jobs"

case "$mode" in
  run)
    echo "== running the default scene"
    ./build/app/pipeflow run
    ;;
  test)
    echo "== running the test suite"
    # Tests run side by side, one per core: one OpenMP thread each keeps them
    # from spinning against each other (results do not depend on the thread count).
    # The quick label: every unit, verification and command-line test that runs in seconds.
    # The physics runs of minutes are left out and run on demand: ctest -L slow (about 11
    # minutes of CPU), ctest -L long (table-reproducing runs, hours).
    OMP_NUM_THREADS=1 ctest --test-dir build --output-on-failure -j"$jobs" -L quick
    ;;
esac
