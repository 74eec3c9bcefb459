#pragma once
// systemd's service watchdog: the unit sets WatchdogSec, the app says READY once its first
// frame is up and then feeds the watchdog from the main loop. A hung render loop stops the
// feeding and systemd restarts the kiosk. Without systemd (or libsystemd) it does nothing.
namespace bs {

class Watchdog {
public:
  Watchdog();
  void ready();
  // Cheap to call every frame: it only notifies at half the watchdog interval.
  void feed(double now_seconds);
  bool enabled() const { return m_interval > 0; }

private:
  double m_interval = 0;  // seconds between notifications, 0 = disabled
  double m_last = -1e9;
};

}  // namespace bs
