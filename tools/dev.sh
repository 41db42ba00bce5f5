#!/usr/bin/env bash
# Seeker's one-command set-up. Installs the Debian packages that are missing (quick when
# all are present), configures and builds a Release tree in build/, then:
#   tools/dev.sh run    runs the main job: the desktop application on env1, or where there is no
#                       display the headless demo (simulate env1, write its picture)
#   tools/dev.sh test   runs every test suite: the Release tree's, then the engine's tests under
#                       ASan + UBSan (build-address/) and the threaded parts under TSan (build-thread/);
#                       SEEKER_SANITIZERS=0 skips the sanitizer trees for a quick local run
#   tools/dev.sh build  only builds
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake ninja-build g++ ccache pkgconf
  libbox2d-dev libeigen3-dev nlohmann-json3-dev libsqlite3-dev
  libtorch-dev libopenblas0-openmp
  qt6-base-dev qt6-svg-dev qt6-charts-dev libqt6opengl6-dev
  libgtest-dev libgmock-dev
  libproj-dev proj-data libgdal-dev gdal-bin
  slurm-wlm munge
  librsvg2-bin sqlite3
  xvfb xauth imagemagick xdotool poppler-utils
  pybind11-dev python3-dev python3-numpy python3-pytest python3-torch
  clang-format
)

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "== installing: ${missing[*]}"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {
  # ccache keys on paths relative to the checkout, so a fresh clone reuses earlier work.
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build --parallel "$(nproc)"
}

# A sanitizer tree beside the Release one: $1 is address or thread (cmake/sanitize.cmake).
sanitizer_build() {
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
  [ -f "build-$1/CMakeCache.txt" ] || cmake -S . -B "build-$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEEKER_SANITIZE="$1"
  cmake --build "build-$1" --parallel "$(nproc)"
}

cmd=${1:-run}
case "$cmd" in
  build) install_packages; build ;;
  run)
    install_packages; build
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
      ./build/app/seeker scenarios/env1.json
    else
      echo "(no display: running the headless demo; the desktop application is build/app/seeker)"
      ./build/app/seeker-cli demo --output out/demo-env1.svg
    fi
    ;;
  test)
    install_packages; build
    QT_QPA_PLATFORM=offscreen ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900
    if [ "${SEEKER_SANITIZERS:-1}" != 0 ]; then
      sanitizer_build address
      ctest --test-dir build-address --output-on-failure --timeout 1800
      sanitizer_build thread
      ctest --test-dir build-thread --output-on-failure --timeout 1800
    fi
    ;;
  *) echo "usage: tools/dev.sh [run|test|build]" >&2; exit 2 ;;
esac
