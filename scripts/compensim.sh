#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing (apt-get, through
# sudo when not root), configures and builds into build/, then runs what was asked.
#   scripts/compensim.sh run     build, then the main job: the desktop application (with no
#                                display, the command-line study it would start from)
#   scripts/compensim.sh test      build, then the whole test suite, then the sanitizer checks
#                                  below (what .ci/run calls)
#   scripts/compensim.sh sanitize  only the sanitizer checks: the core, the CLI and their tests
#                                  (CLI contract and fuzz targets included) built with ASan + UBSan
#                                  into build-asan/ (docs/testing.md)
#   scripts/compensim.sh build     build only
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-run}
case "$mode" in run|test|sanitize|build) ;; *) echo "usage: $0 run|test|sanitize|build" >&2; exit 2 ;; esac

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

# ASan + UBSan, every finding fatal, without the GUI (its libraries are not built with the
# sanitizers). clang-14 also builds tests/fuzz as libFuzzer targets that fuzz in their tests;
# with gcc alone they replay their seed corpus.
sanitizer_checks() {
  local start=$SECONDS compilers=(-DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++) libfuzzer=OFF
  if command -v clang++-14 >/dev/null && command -v clang-14 >/dev/null; then
    compilers=(-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14)
    libfuzzer=ON
  fi
  # -O1 with line tables only: the sanitizers' recommended level, and the build's compile time
  # is most of the check's; assertions (Eigen's index checks) stay on.
  cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${compilers[@]}" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCOMPENSIM_BUILD_GUI=OFF -DCOMPENSIM_BUILD_BENCHMARKS=OFF -DCOMPENSIM_SANITIZE=ON \
    -DCOMPENSIM_LIBFUZZER=$libfuzzer >/dev/null
  cmake --build "$root/build-asan" -j "$(nproc)"
  local symbolizer
  symbolizer=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
  # qt6.qt_only_half builds the GUI's Qt half in a build of its own: not a sanitizer check.
  (cd "$root/build-asan" &&
    env ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ${symbolizer:+ASAN_SYMBOLIZER_PATH=$symbolizer} \
    ctest --output-on-failure -j "$(nproc)" -E '^qt6[.]')
  echo "sanitizer checks: $((SECONDS - start)) s" >&2
}

install_missing_packages
if [ "$mode" = sanitize ]; then sanitizer_checks; exit; fi
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j "$(nproc)"

case "$mode" in
  run)
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then exec "$root/build/bin/compensim"; fi
    echo "no display: running the command-line study instead (the GUI needs X11 or Wayland)" >&2
    exec "$root/build/bin/compensim-cli" run small-object-paper ;;
  test)
    (cd "$root/build" && ctest --output-on-failure -j "$(nproc)")
    sanitizer_checks ;;
  build) ;;
esac
