#!/usr/bin/env bash
# On a desktop (X11 or Wayland): lets the user logged in at the seat read pen tablets, so
# Bio-Sketch gets the pen's pressure, tilt and eraser end through libinput instead of
# SDL's plain mouse. Installs deploy/udev/70-biosketch-input.rules (its `uaccess` tag)
# and applies it to the tablets already plugged in; no new login is needed.
# The alternative, `usermod -aG input USER` plus a new login, also opens keyboards and
# mice to every program of that user.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
if [ "$(id -u)" != 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "install-tablet-access: run as root (or install sudo)" >&2; exit 1; }
  exec sudo "$0" "$@"
fi
install -m 0644 "$src/deploy/udev/70-biosketch-input.rules" /etc/udev/rules.d/
udevadm control --reload-rules
udevadm trigger --subsystem-match=input --action=change
udevadm settle || true
found=0
for dev in /dev/input/event*; do
  [ -e "$dev" ] || continue
  props="$(udevadm info --query=property --name="$dev" 2>/dev/null || true)"
  grep -qx 'ID_INPUT_TABLET=1' <<<"$props" || continue
  grep -qx 'ID_INPUT_TABLET_PAD=1' <<<"$props" && continue
  found=1
  echo "install-tablet-access: $dev: $(cat "/sys/class/input/${dev##*/}/device/name" 2>/dev/null || echo tablet)"
done
[ "$found" = 1 ] || echo "install-tablet-access: no tablet plugged in now; one plugged in later is readable too"
echo "install-tablet-access: done; biosketch picks the tablet up (its log says 'pen tablet: using ...')"
