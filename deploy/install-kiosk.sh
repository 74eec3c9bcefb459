#!/usr/bin/env bash
# Installs Bio-Sketch as a kiosk service on a board without a desktop (run as root):
# builds in place under /opt/biosketch, adds the `biosketch` user, the udev rule and the
# systemd unit, and enables it.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
[ "$(id -u)" = 0 ] || { echo "install-kiosk: run as root" >&2; exit 1; }
if [ "$src" != /opt/biosketch ]; then
  mkdir -p /opt/biosketch
  cp -a "$src"/. /opt/biosketch/
fi
cd /opt/biosketch
deploy/packages.sh build
deploy/build.sh --target biosketch
id biosketch >/dev/null 2>&1 || useradd --system --create-home --groups input,video,render biosketch
install -m 0644 deploy/udev/70-biosketch-input.rules /etc/udev/rules.d/
install -m 0644 deploy/systemd/biosketch.service /etc/systemd/system/
udevadm control --reload-rules 2>/dev/null || true
systemctl daemon-reload
systemctl enable --now biosketch.service
echo "install-kiosk: running; logs: journalctl -u biosketch -f"
