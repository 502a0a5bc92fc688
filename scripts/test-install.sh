#!/usr/bin/env bash
# CTest install-package: `cmake --install` the build into a fresh prefix, build
# examples/api against the installed package (find_package(slc)) and run it on an
# example shader; the installed slc must check the same shader.
# usage: test-install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
for f in bin/slc bin/slsample include/slrt/abi.h include/slc/sampler/Scene.h \
         include/slc/ir/Builtins.def lib/cmake/slc/slcConfig.cmake; do
  [ -e "$tmp/prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
cmake -S "$src/examples/api" -B "$tmp/api" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER=clang-19 -DCMAKE_CXX_COMPILER=clang++-19 \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" >"$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/api" >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
# The consumer compiles against the installed headers only.
if grep -q -- "-I$src" "$tmp/api/build.ninja"; then
  echo "examples/api includes the source tree"; exit 1
fi
SLC_CACHE_DIR="$tmp/cache" "$tmp/api/slc-api-sample" "$src/examples/matte.sl" | tee "$tmp/out"
grep -q '^matte: [0-9]* bytes of C, 256 cells in am4, Ci in \[' "$tmp/out"
"$tmp/prefix/bin/slc" -fsyntax-only "$src/examples/matte.sl"
echo "install-package: 1 passed, 0 failed"
