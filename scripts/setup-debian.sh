#!/usr/bin/env bash
# Installs every Debian 12 package bodyfollow needs to build, test and run.
# Idempotent: packages already present are left alone; prints what it installed.
# Only Debian's own repositories are used; nothing is downloaded from anywhere else.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang-format git
  # core + kinematics
  libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libnlopt-cxx-dev liborocos-kdl-dev
  # configuration, CLI, logging, data
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libboost-math-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  # simulation and headless rendering (MuJoCo 2.2.2's CMake config needs qhull)
  libmujoco-dev libqhull-dev libegl-dev libgl-dev libosmesa6-dev zlib1g-dev
  # operator display, encoders, desktop window
  libcairo2-dev libfontconfig-dev fonts-dejavu-core libturbojpeg0-dev libsdl2-dev ffmpeg xvfb
  # desktop operator test and screenshot: real X key events (xdotool), window grab (xwd)
  xdotool x11-apps
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
echo "setup-debian: installing ${#missing[@]} package(s): ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup-debian: installed ${missing[*]}"
