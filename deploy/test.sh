#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite:
#  1. the core-only configuration (no SDL, EGL, GL or libinput looked for) builds and
#     passes its tests, and none of its binaries links a graphics library;
#  2. the full Release build passes every test, render tests under GLES 3.0.
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/packages.sh test
jobs=$(nproc 2>/dev/null || echo 2)

# Mesa's shader cache wants a folder it can write; tests get their own.
export MESA_SHADER_CACHE_DIR="$PWD/build/mesa-shader-cache"
mkdir -p "$MESA_SHADER_CACHE_DIR"
export MESA_GLES_VERSION_OVERRIDE=3.0

# The Khronos glTF validator (npm package pinned in tests/io/package.json) checks our
# exports; without Node.js or the registry its test reports itself skipped, never passed.
if [ -f tests/io/package.json ]; then
  (cd tests/io && npm ci --silent --no-audit --no-fund) || echo "test: npm could not install the glTF validator; its test will be skipped"
fi

echo "== core-only build (no GL) =="
cmake -S . -B build/core-only -DBIOSKETCH_CORE_ONLY=ON -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/core-only -j"$jobs"
leaks=$(find build/core-only -type f -executable -name 'test_*' -o -type f -name 'biosketch-core-bench' | \
  xargs -r ldd 2>/dev/null | grep -E 'libSDL2|libEGL|libGLES|libGL\.|libinput' || true)
if [ -n "$leaks" ]; then
  echo "test: the core-only build links graphics or input libraries:" >&2
  echo "$leaks" >&2
  exit 1
fi
ctest --test-dir build/core-only --output-on-failure -j"$jobs"

echo "== full build =="
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j"$jobs"
ctest --test-dir build/release --output-on-failure -j"$jobs"
