#!/usr/bin/env bash
# The Debian package, end to end (cmake/Packaging.cmake): cpack builds it, lintian finds no
# error in it, apt-get installs it, and the installed programs run from an empty folder with the
# build tree out of reach; then apt-get removes it and nothing of it is left in /usr.
#
#   test_package.sh BUILD_DIR SOURCE_DIR
#
# Needs root (it installs a package) and exits 77, skipped, without it. lintian, appstreamcli
# and desktop-file-validate missing: skipped too, but with CI set the test fails instead. An
# acrl-studio package installed before the test is replaced by this build's, and removed.
set -uo pipefail

build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
skip=77

say() { echo "test_package: $*"; }
fail() {
  say "FAIL: $*"
  exit 1
}

if [ "$(id -u)" -ne 0 ]; then
  say "skipped: installing the package needs root (run ctest as root, e.g. in CI)"
  exit $skip
fi
for tool in cpack apt-get dpkg dpkg-deb lintian appstreamcli desktop-file-validate; do
  if ! command -v "$tool" >/dev/null; then
    [ -n "${CI:-}" ] && fail "$tool is missing (Debian: lintian, appstream, desktop-file-utils)"
    say "skipped: $tool is missing (./dev.sh installs it)"
    exit $skip
  fi
done

work=$(mktemp -d /tmp/acrl-package-XXXXXX)
installed=0
cleanup() {
  if [ $installed -eq 1 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get remove -y -q acrl-studio >/dev/null 2>&1
  fi
  rm -rf "$work"
}
trap cleanup EXIT

# 1. build the package
say "cpack -G DEB"
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/cpack" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack failed"; }
version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
deb="$work/cpack/acrl-studio_${version}_amd64.deb"
[ -f "$deb" ] || { cat "$work/cpack.log"; fail "no $(basename "$deb") from cpack"; }
say "built $(basename "$deb") ($(stat -c %s "$deb") bytes)"
dpkg-deb -f "$deb" Depends | grep -q 'libqt6core6' ||
  fail "the Depends field lacks the computed shared-library dependencies"

# 2. lintian: no error (warnings and notes are printed)
say "lintian --fail-on error"
lintian --fail-on error --display-info "$deb" 2>&1 | grep -v 'running with root privileges'
[ "${PIPESTATUS[0]}" -eq 0 ] || fail "lintian reports errors"

# 3. install it as a user would
if dpkg-query -W -f='${Status}' acrl-studio 2>/dev/null | grep -q 'ok installed'; then
  say "note: replacing the acrl-studio package installed before the test"
fi
# (without the recommended packages: what Depends names must be enough, and the test never
# reaches the network for a recommendation)
installed=1
(cd "$work/cpack" &&
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
    "./$(basename "$deb")") >"$work/apt.log" 2>&1 ||
  { cat "$work/apt.log"; fail "apt-get install failed"; }
dpkg -L acrl-studio | sort >"$work/files.txt"

# every file cmake/Packaging.cmake installs, at its place
while read -r file; do
  [ -z "$file" ] && continue
  [ -f "/usr/$file" ] && grep -qx "/usr/$file" "$work/files.txt" || fail "/usr/$file is missing"
done <"$build/packaging/expected_files.txt"
# each PNG icon is as large as its folder says (width and height at bytes 16-23 of the header)
for png in /usr/share/icons/hicolor/*x*/apps/acrl-studio.png; do
  size=${png#/usr/share/icons/hicolor/}
  size=${size%%x*}
  read -r w0 w1 w2 w3 h0 h1 h2 h3 < <(od -An -tu1 -j16 -N8 "$png")
  w=$(((w0 << 24) + (w1 << 16) + (w2 << 8) + w3))
  h=$(((h0 << 24) + (h1 << 16) + (h2 << 8) + h3))
  [ "$w" -eq "$size" ] && [ "$h" -eq "$size" ] || fail "$png is ${w}x${h}, not ${size}x${size}"
done
# the metainfo's release and the changelog's first entry are this version
grep -q "<release version=\"$version\"" /usr/share/metainfo/io.github.acrl_studio.metainfo.xml ||
  fail "the AppStream metainfo has no release $version"
zcat /usr/share/doc/acrl-studio/changelog.gz | head -1 | grep -qF "acrl-studio ($version)" ||
  fail "the changelog's first entry is not $version"
grep -q '^License: Expat' /usr/share/doc/acrl-studio/copyright ||
  fail "the copyright file lacks the Myo recordings' MIT (Expat) licence"

say "desktop-file-validate, appstreamcli validate --no-net"
desktop-file-validate /usr/share/applications/io.github.acrl_studio.desktop ||
  fail "desktop-file-validate rejects the desktop entry"
appstreamcli validate --no-net /usr/share/metainfo/io.github.acrl_studio.metainfo.xml ||
  fail "appstreamcli rejects the metainfo"
if [ -f /usr/share/bash-completion/completions/acrl-cli ]; then
  bash -c 'source /usr/share/bash-completion/completions/acrl-cli && complete -p acrl-cli' \
    >/dev/null || fail "the bash completion registers nothing for acrl-cli"
fi

# the programs name neither the source nor the build tree
for program in /usr/bin/acrl-cli /usr/bin/acrl-studio; do
  if readelf -d "$program" | grep -E 'RPATH|RUNPATH'; then fail "$program has a run path"; fi
  ldd "$program" | grep -F -e "$build" -e "$source" && fail "$program loads from the tree"
  grep -qF "$build" "$program" && fail "$program names the build tree $build"
done

# 4. run them from an empty folder, with a clean environment, and the trees hidden under empty
# file systems where this machine allows it (unshare: a mount namespace of the test's own)
run="$work/run"
mkdir -p "$run/home" "$work/xdg"
chmod 700 "$work/xdg"
cat >"$work/session.sh" <<'EOF'
set -euo pipefail
for dir in "$@"; do
  if [ -d "$dir" ] && [ "${ACRL_HIDE_TREES:-0}" = 1 ]; then
    mount -t tmpfs empty "$dir"
    [ -z "$(ls -A "$dir")" ] || { echo "$dir is still visible"; exit 1; }
  fi
done
cd "$RUN"
acrl-cli batch --conditions simC,simCF --runs 2 --steps 2000 --out b
acrl-cli report --batch b --out r
acrl-cli render --out x.png --left 0.9 --right 0.6
acrl-cli emg --input /usr/share/acrl-studio/myo-readings/21547-1/1.txt --out emg.csv
acrl-studio --version >version.txt
acrl-studio --autostart --quit-after 5
EOF
hide=0
if unshare -m true 2>/dev/null; then
  hide=1
  say "running the installed programs in $run, the source and build trees hidden"
else
  say "running the installed programs in $run (unshare is not allowed here: the trees stay)"
fi
isolated=(env -i PATH=/usr/bin:/bin HOME="$run/home" QT_QPA_PLATFORM=offscreen RUN="$run"
          XDG_RUNTIME_DIR="$work/xdg" ACRL_HIDE_TREES=$hide)
if [ $hide -eq 1 ]; then
  unshare -m "${isolated[@]}" bash "$work/session.sh" "$build" "$source" || fail "a program failed"
else
  "${isolated[@]}" bash "$work/session.sh" || fail "a program failed"
fi
[ "$(ls "$run"/b/runs/*.csv | wc -l)" -eq 4 ] || fail "batch wrote not 4 run CSVs"
for file in b/summary.json r/summary.md r/statistics.csv x.png emg.csv; do
  [ -s "$run/$file" ] || fail "$file is missing or empty"
done
ls "$run"/r/*.png >/dev/null 2>&1 || fail "report drew no figure"
[ "$(head -c 4 "$run/x.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "x.png is no PNG"
grep -qx "acrl-studio $version" "$run/version.txt" || fail "acrl-studio --version: $(cat \
  "$run/version.txt")"
find "$run/home" -name '*.sqlite' | grep -q . || fail "the studio session stored no database"

# 5. remove it: no file of the package is left
say "apt-get remove"
DEBIAN_FRONTEND=noninteractive apt-get remove -y -q acrl-studio >"$work/apt.log" 2>&1 ||
  { cat "$work/apt.log"; fail "apt-get remove failed"; }
installed=0
dpkg-query -W -f='${Status}' acrl-studio 2>/dev/null | grep -q 'ok installed' &&
  fail "acrl-studio is still installed"
left=0
while read -r path; do
  if [ -f "$path" ] || [ -L "$path" ]; then
    say "left behind: $path"
    left=1
  fi
done <"$work/files.txt"
for dir in /usr/share/acrl-studio /usr/share/doc/acrl-studio; do
  [ -e "$dir" ] && say "left behind: $dir" && left=1
done
[ $left -eq 0 ] || fail "files of the package are left in /usr"
say "passed"
