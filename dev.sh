#!/usr/bin/env bash
# Set-up, build and test entry point for a fresh Debian 12 machine.
#
#   ./dev.sh start   install what is missing, build Release, start the application (with no
#                    display: the simulated study headless, with its report)
#   ./dev.sh test    install what is missing, build, run every test (ctest: the unit, CLI, UI
#                    and device tests, the style checks (label style: clang-format, line width,
#                    function length) and a 10 s fuzz run of each reader), then the core, store
#                    and UI tests again under AddressSanitizer + UndefinedBehaviorSanitizer, and
#                    the threaded parts' tests under ThreadSanitizer
#   ./dev.sh build   install and build only
#   ./dev.sh package install, build, and make the Debian package build/acrl-studio_VERSION_amd64.deb
#                    (cpack -G DEB; install it with sudo apt-get install ./build/acrl-studio_*.deb)
#
# Build folders: build/ (Release), build-asan/ (ASan+UBSan) and build-tsan/ (TSan, only the
# threaded parts' tests). The sanitizer builds are -O1 with line tables (-g1), without the
# benchmarks; their tests run with tests/sanitizers/ (options and suppressions). Set JOBS to
# change the parallelism (default: the number of cores).
set -euo pipefail
cd "$(dirname "$0")"

JOBS=${JOBS:-$(nproc)}

# Debian 12 packages the build, the tests and the application need. clang and its runtime build
# the fuzz target; clang-format (14 on Debian 12) is the style check's; dbus and python3-dbusmock
# run the mock BlueZ of the Bluetooth tests, slurm-wlm and munge the one-node Slurm cluster of
# tests/cluster/ (with CI set, their absence fails those tests).
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  qt6-base-dev qt6-connectivity-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6sql6-sqlite libqcustomplot-dev qt6-svg-dev
  libsimbody-dev libeigen3-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  fonts-dejavu-core qt6-translations-l10n
  clang libclang-rt-14-dev clang-format
  dbus python3-dbusmock python3-gi
  slurm-wlm munge
  dpkg-dev lintian appstream desktop-file-utils librsvg2-bin  # the .deb: cpack, its checks, icons
  groff-base man-db  # the man pages' check (tests/docs)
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

# prints how long the step named $1 took, for CI's time budget
timed() {
  local what=$1 start=$SECONDS
  shift
  "$@"
  echo "dev.sh: $what took $((SECONDS - start)) s"
}

# the sanitizer builds: -O1 (about half the compile time of -O2, and the sanitizers' reports
# stay readable), line tables only (enough for their stacks)
SANITIZER_FLAGS=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
                 -DACRL_BUILD_TESTS=ON -DACRL_BUILD_BENCHMARKS=OFF)

run_tests() {
  timed "the Release build" build_release
  echo "dev.sh: Release tests"
  (cd build && timed "the Release tests" ctest --output-on-failure -j "$JOBS")

  echo "dev.sh: core, store and UI tests under AddressSanitizer + UBSan"
  configure build-asan "${SANITIZER_FLAGS[@]}" -DACRL_SANITIZE=ON -DACRL_CORE_ONLY=OFF
  timed "the ASan build" cmake --build build-asan -j "$JOBS"
  (cd build-asan && timed "the ASan tests" asan_tests)

  echo "dev.sh: the threaded parts' tests under ThreadSanitizer"
  configure build-tsan "${SANITIZER_FLAGS[@]}" -DACRL_SANITIZE_THREAD=ON
  timed "the TSan build" cmake --build build-tsan -j "$JOBS" --target threaded_tests
  (cd build-tsan && timed "the TSan tests" tsan_tests)
}

# The tests that hold a rate to the clock (the walk-throughs count the armband's samples to 1 %
# of 200 Hz, the live faults time a stalled link, the arm view counts its frames per second) run
# alone after the rest, with a second try: the sanitizers slow them, and a memory error or a
# race shows again on the second run.
TIMED_TESTS='^(test_walkthrough.*|test_live_faults|test_arm_view)$'

# the core, store and UI tests
asan_tests() {
  ctest --output-on-failure -j "$JOBS" -L '^(core|store|ui)$' -E "$TIMED_TESTS"
  ctest --output-on-failure --repeat until-pass:2 -L '^(core|store|ui)$' -R "$TIMED_TESTS"
}

# the session runner, the database writer, the batch and sweep runners (label threads); the Myo
# client over the mock BlueZ (its acrl-cli cases are the Release run's); the arm view's worker
tsan_tests() {
  ctest --output-on-failure -j "$JOBS" -L '^threads$'
  ctest --output-on-failure -j "$JOBS" -R '^MockBluezTest\.' -E '^MockBluezTest\.Cli'
  ctest --output-on-failure --repeat until-pass:2 -R '^test_arm_view$'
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

# the Debian package (cmake/Packaging.cmake), from the Release build
build_package() {
  build_release
  rm -f build/acrl-studio_*.deb
  (cd build && cpack -G DEB)
  local deb
  deb=$(ls build/acrl-studio_*_*.deb)
  echo "dev.sh: the package is $deb (install it: sudo apt-get install ./$deb)"
}

case "${1:-}" in
  start) shift; install_missing; start_app "$@" ;;
  test) install_missing; run_tests ;;
  build) install_missing; build_release ;;
  package) install_missing; build_package ;;
  *) echo "usage: ./dev.sh start|test|build|package" >&2; exit 2 ;;
esac
