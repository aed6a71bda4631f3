#!/bin/sh
# Builds and runs tests/qt6 (the Qt-only half of the GUI against Qt 6) in BUILD_DIR.
# Exit 77 (CTest: skipped) when CMake finds no Qt 6 Widgets (Debian: qt6-base-dev).
# usage: scripts/check-qt6.sh BUILD_DIR
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:?usage: scripts/check-qt6.sh BUILD_DIR}
mkdir -p "$build"
generator=
command -v ninja >/dev/null 2>&1 && generator="-G Ninja"
# shellcheck disable=SC2086
if ! cmake -S "$here/tests/qt6" -B "$build" $generator -DCMAKE_BUILD_TYPE=Release >"$build/configure.log" 2>&1; then
  if grep -q 'Could not find a package configuration file provided by "Qt6' "$build/configure.log" ||
     grep -q 'Could NOT find Qt6' "$build/configure.log"; then
    echo "no Qt 6 Widgets (Debian: qt6-base-dev): skipped"
    exit 77
  fi
  cat "$build/configure.log"
  exit 1
fi
cmake --build "$build" --parallel 2
"$build/qt6_smoke"
