#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing (apt-get, through
# sudo when not root), configures and builds into build/, then runs what was asked.
#   scripts/compensim.sh run     build, then the main job: the desktop application (with no
#                                display, the command-line study it would start from)
#   scripts/compensim.sh test    build, then the whole test suite (what .ci/run calls)
#   scripts/compensim.sh build   build only
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-run}
case "$mode" in run|test|build) ;; *) echo "usage: $0 run|test|build" >&2; exit 2 ;; esac

install_missing_packages() {
  local missing=()
  while read -r package; do
    [ -z "$package" ] || [ "${package#\#}" != "$package" ] && continue
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done <"$root/scripts/debian-packages.txt"
  [ ${#missing[@]} -eq 0 ] && return
  echo "installing: ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

install_missing_packages
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j "$(nproc)"

case "$mode" in
  run)
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then exec "$root/build/bin/compensim"; fi
    echo "no display: running the command-line study instead (the GUI needs X11 or Wayland)" >&2
    exec "$root/build/bin/compensim-cli" run small-object-paper ;;
  test) cd "$root/build" && exec ctest --output-on-failure -j "$(nproc)" ;;
  build) ;;
esac
