#!/usr/bin/env bash
# Runs the kiosk. Installs missing Debian packages, builds Release, then:
#  - with a display (X11, Wayland, or a DRM device for boards without a desktop):
#    starts Bio-Sketch fullscreen (extra arguments are passed on, e.g. --window 1280x800);
#  - with none: runs headless, replays the bundled case-study trace (a branching vessel
#    with cells, painted with the brush) and writes its frames to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/packages.sh build
deploy/build.sh --target biosketch
app=build/release/src/app/biosketch

has_display() {
  [ -n "${WAYLAND_DISPLAY:-}" ] || [ -n "${DISPLAY:-}" ] || compgen -G "/dev/dri/card*" >/dev/null
}

if [ "${BIOSKETCH_HEADLESS:-0}" != 1 ] && has_display; then
  exec "$app" "$@"
fi

echo "run: no display found (no X11/Wayland, no /dev/dri): running headless"
mkdir -p out/frames
rm -f out/frames/frame_*.png
"$app" --headless --replay content/traces/case_study.json --frames out/frames --fps 10 --screenshot out/demo.png "$@"
echo "run: the replay's frames are in $(pwd)/out/frames/ and its last frame is $(pwd)/out/demo.png"
