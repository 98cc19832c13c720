#!/usr/bin/env bash
# Set-up, build and test entry point for a fresh Debian 12 machine.
#
#   ./dev.sh start   install what is missing, build Release, start the application (with no
#                    display: the simulated study headless, with its report)
#   ./dev.sh test    install what is missing, build, run every test (ctest), then the core's
#                    unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer
#   ./dev.sh build   install and build only
#
# Build folders: build/ (Release) and build-asan/ (sanitizers). Set JOBS to change the
# parallelism (default: the number of cores).
set -euo pipefail
cd "$(dirname "$0")"

JOBS=${JOBS:-$(nproc)}

# Debian 12 packages the build, the tests and the application need. clang and its runtime build
# the fuzz target; dbus and python3-dbusmock run the mock BlueZ of the Bluetooth tests.
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  qt6-base-dev qt6-connectivity-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6sql6-sqlite libqcustomplot-dev
  libsimbody-dev libeigen3-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  fonts-dejavu-core
  clang libclang-rt-14-dev
  dbus python3-dbusmock python3-gi
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "dev.sh: all ${#PACKAGES[@]} packages are installed"
    return
  fi
  echo "dev.sh: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

configure() {  # configure DIR [cmake options...]
  local dir=$1
  shift
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # paths relative to the checkout in ccache's keys: another clone of the same tree (CI's) reuses
  # the objects this machine already compiled
  export CCACHE_BASEDIR="$PWD"
  cmake -S . -B "$dir" -G Ninja "${launcher[@]}" "$@"
}

build_release() {
  configure build -DCMAKE_BUILD_TYPE=Release -DACRL_BUILD_TESTS=ON -DACRL_BUILD_BENCHMARKS=ON
  cmake --build build -j "$JOBS"
}

run_tests() {
  build_release
  echo "dev.sh: Release tests"
  (cd build && ctest --output-on-failure -j "$JOBS")
  echo "dev.sh: core unit tests under AddressSanitizer + UBSan"
  configure build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACRL_SANITIZE=ON -DACRL_CORE_ONLY=ON -DACRL_BUILD_TESTS=ON -DACRL_BUILD_BENCHMARKS=OFF
  cmake --build build-asan -j "$JOBS"
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --output-on-failure -j "$JOBS" -L core)
}

start_app() {
  build_release
  if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    echo "dev.sh: starting ACRL Studio (build/bin/acrl-studio $*)"
    exec build/bin/acrl-studio "$@"
  fi
  # no screen to show a window on: run the paper's simulated study headless instead
  local out="${ACRL_DATA_DIR:-$HOME/acrl-data}/batch-$(date +%Y%m%d-%H%M%S)"
  echo "dev.sh: no display found, so no window can open; running sim(C) and sim(C+F) headless instead,"
  echo "dev.sh: 30 seeds each, into $out (the report is written to $out/report)"
  build/bin/acrl-cli batch --conditions simC,simCF --runs 30 --seed 1 --jobs "$JOBS" --out "$out"
  build/bin/acrl-cli report --batch "$out" --out "$out/report"
  echo "dev.sh: per-run CSVs, summary.json and the report are in $out"
}

case "${1:-}" in
  start) shift; install_missing; start_app "$@" ;;
  test) install_missing; run_tests ;;
  build) install_missing; build_release ;;
  *) echo "usage: ./dev.sh start|test|build" >&2; exit 2 ;;
esac
