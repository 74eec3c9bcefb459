#!/usr/bin/env bash
# Starts the kiosk on a board without a desktop: SDL's kmsdrm video driver on the first
# DRM card, pen and touch through libinput (the app opens it itself on kmsdrm).
# On a desktop session, run deploy/run.sh instead.
set -euo pipefail
cd "$(dirname "$0")/.."
export SDL_VIDEODRIVER="${SDL_VIDEODRIVER:-kmsdrm}"
# Mesa's shader cache in the kiosk user's home, so shaders compile once per board.
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$HOME/.cache/mesa_shader_cache}"
mkdir -p "$MESA_SHADER_CACHE_DIR" 2>/dev/null || true
exec build/release/src/app/biosketch "$@"
