#!/usr/bin/env bash
# FlexNav set-up on Debian 12: installs the Debian packages that are missing (idempotent), then
# configures and builds into build/, then runs what was asked.
#   ./flexnav.sh build          install + build everything (the default)
#   ./flexnav.sh demo [ARGS]    install + build the flexnav program, then the main job: build/bin/flexnav demo ARGS
#   ./flexnav.sh test [ARGS]    ... then every test: ctest ARGS
set -euo pipefail
cd "$(dirname "$0")"

# docs/architecture.md's libraries, plus the -dev packages that ParaView 5.11's CMake config wants.
PACKAGES=(
  cmake g++ make
  paraview paraview-dev python3-paraview
  libeigen3-dev libceres-dev libopencv-dev libassimp-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev
  xvfb xauth libopenigtlink-dev openmpi-bin iproute2
  clang libclang-rt-14-dev
  libopenmpi-dev python3-mpi4py libhdf5-mpi-dev libnetcdf-dev libgdal-dev
  libutfcpp-dev libdouble-conversion-dev liblz4-dev liblzma-dev libtiff-dev libtheora-dev
  libpng-dev libjpeg-dev libxml2-dev libexpat1-dev zlib1g-dev libboost-dev
  libglew-dev libgl2ps-dev libgl-dev libx11-dev libfreetype-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  # The plugin's help in ParaView's Properties panel (xmlpatterns, Qt5 Help's qhelpgenerator), and
  # the Qt SVG plugin that draws the ParaView GUI's icons (Debian's paraview does not pull it in).
  qtxmlpatterns5-dev-tools qttools5-dev qttools5-dev-tools libqt5svg5
  # The firmware's Cortex-M4 build check (tests/firmware/cross_compile_cortex_m4.sh).
  gcc-arm-none-eabi binutils-arm-none-eabi
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "flexnav.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# build [TARGET...]: everything by default; the demo needs only the `flexnav` program.
build() {
  local targets=()
  [ $# -gt 0 ] && targets=(--target "$@")
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
  cmake --build build -j "$(nproc)" "${targets[@]}" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
  echo "flexnav.sh: built ${*:-everything} in build/ (log: build.log)"
}

verb="${1:-build}"
[ $# -gt 0 ] && shift
case "$verb" in
  build) install_missing; build ;;
  demo)  install_missing; build flexnav; exec ./build/bin/flexnav demo "$@" ;;
  test)  install_missing; build; cd build && exec ctest --output-on-failure "$@" ;;
  -h|--help|help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//' ;;
  *) echo "flexnav.sh: unknown command '$verb' (build, demo or test)" >&2; exit 2 ;;
esac
