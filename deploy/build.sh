#!/usr/bin/env bash
# Configures and builds the Release app into build/release (incremental after the first run).
#   deploy/build.sh [extra cmake --build args, e.g. --target biosketch]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j"$jobs" "$@"
