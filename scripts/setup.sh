#!/usr/bin/env bash
# Installs every Debian bookworm package ohprl builds, tests and runs with. Idempotent: when
# everything is present it changes nothing and does not touch the network.
set -euo pipefail

packages=(
  # toolchain, and the one code style (scripts/format.sh)
  cmake g++ ninja-build pkg-config clang-format
  # libFuzzer targets (scripts/fuzz.sh): clang and its sanitizer runtimes
  clang libclang-rt-14-dev
  # engine: scheduler, pipeline files, plots
  libtbb-dev libyaml-cpp-dev libopencv-dev
  # simulation, geometry and learning (MuJoCo's CMake target needs libqhull-dev's include dir)
  libmujoco-dev libqhull-dev libosmesa6-dev libembree-dev liboctomap-dev libeigen3-dev
  libopenblas-dev
  # the learner's float products on AVX-512 whatever OPENBLAS_CORETYPE says (engine/nn/gemm_backend.h)
  libdnnl-dev
  # a real SpaceMouse operator (spacenavd's client library; its header includes Xlib.h, which
  # libspnav-dev does not pull in)
  libspnav-dev libx11-dev
  # the --view window (apps/viewer: GLFW over GLX, Mesa's software GL) and its tests under a
  # virtual X server, keys pressed by xdotool
  libglfw3-dev libglx-mesa0 libgl1-mesa-dri xvfb xauth xdotool
  # the robot protocol (bridge/): its messages as MessagePack through nlohmann-json
  # (header-only), carried by ZeroMQ (libzmq and its header-only C++ binding)
  nlohmann-json3-dev libzmq3-dev cppzmq-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the experiment runner's Slurm backend, tested against a one-node cluster on this machine
  # (scripts/slurm_local.sh)
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
