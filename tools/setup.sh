#!/usr/bin/env bash
# Installs the Debian 12 packages rogue needs, skipping those already present. Run as root (or
# with sudo available). Safe to run again.
set -euo pipefail
packages=(g++ cmake make libeigen3-dev libboost-graph-dev doctest-dev libbenchmark-dev
          libnanoflann-dev nlohmann-json3-dev libcli11-dev libyaml-cpp-dev python3-matplotlib python3-yaml python3-jsonschema clang-format
          libmujoco-dev libqhull-dev  # MuJoCo 2.2.2 for the optional adapter; its CMake config needs qhull
          libompl-dev  # OMPL 1.5.2 for the optional rogue::ompl adapter
          libopenmpi-dev openmpi-bin  # Open MPI 4.1 for the optional rogue::mpi roadmap builder
          pkg-config dpkg-dev file  # the rogue.pc and .deb tests: pkg-config, cpack's dpkg-shlibdeps and file
          clang-14 libclang-rt-14-dev  # the clang++ 14 build and the libFuzzer harnesses (tests/fuzz/)
          librsvg2-bin)  # rsvg-convert: PNGs of the SVG pictures (docs, the demo_pictures test)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get install -y -q "${missing[@]}" >/dev/null ||
  { $sudo apt-get update -q >/dev/null && $sudo apt-get install -y -q "${missing[@]}" >/dev/null; }
