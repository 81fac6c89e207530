#!/usr/bin/env bash
# Installs every Debian package the project builds, tests and renders with.
# Nothing is vendored: every dependency is a Debian package (README "Layout" says which layer uses which).
# gnuplot-nox draws the plots of `twin report` (its pngcairo terminal).
# clang builds the libFuzzer targets; its fuzzer runtime (libclang_rt.fuzzer) is in
# libclang-rt-14-dev on Debian 12, only recommended by clang, hence libclang-rt-dev by name.
# ccache serves the repeated builds of scripts/test.sh (its objects are shared between clones).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev coinor-libipopt-dev
  libmujoco-dev libqhull-dev
  libosmesa6-dev libegl-dev libegl1-mesa-dev libgl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libpng-dev ffmpeg
  libfreetype-dev fonts-dejavu-core
  gnuplot-nox
  clang-tidy python3
  clang libclang-rt-dev
  ccache
)
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
