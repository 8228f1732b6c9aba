#!/usr/bin/env bash
# `cmake --install` of the build tree staged into a throw-away root (DESTDIR, as a packager does), then a
# ten-line consumer configured with find_package(binnacle) against it, built and run; and the installed
# program run on the sample swing.
# Usage: test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }
prefix=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")
libdir=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:PATH=//p' "$build/CMakeCache.txt")
root=$tmp/root
DESTDIR=$root cmake --install "$build" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
grep -q "Installing: $root" "$tmp/install.log" || fail "cmake --install wrote outside DESTDIR"
p=$root$prefix
for f in bin/binnacle libexec/binnacle/binnacle-full include/binnacle/core/model.hpp include/binnacle/version.hpp \
         "$libdir/cmake/binnacle/binnacleConfig.cmake" "$libdir/libbinnacle_core.a" share/binnacle/wmm/wmm2025.wmm; do
  [ -e "$p/$f" ] || fail "the install tree has no $prefix/$f"
done
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$p" \
  -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configuring the consumer"; }
cmake --build "$tmp/consumer" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "building the consumer"; }
out=$("$tmp/consumer/consumer")
[ "$out" = "1.00005" ] || fail "the consumer printed '$out', not 1.00005 (asin(pi/180) in degrees)"
"$p/bin/binnacle" analyze "$src/examples/swing.csv" --json > "$tmp/analysis.json" || fail "the installed binnacle analyze"
grep -q '"coefficients"' "$tmp/analysis.json" || fail "the installed binnacle analyze printed no coefficients"
echo "install: the staged tree, the consumer (δ = $out° on 090°) and the installed program work"
echo "1 passed, 0 failed"
