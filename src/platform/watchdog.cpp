#include "platform/watchdog.hpp"

#ifdef BIOSKETCH_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace bs {

Watchdog::Watchdog() {
#ifdef BIOSKETCH_HAVE_SYSTEMD
  uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0) m_interval = double(usec) * 1e-6 / 2.0;
#endif
}

void Watchdog::ready() {
#ifdef BIOSKETCH_HAVE_SYSTEMD
  sd_notify(0, "READY=1");
#endif
}

void Watchdog::feed(double now) {
  if (m_interval <= 0 || now - m_last < m_interval) return;
  m_last = now;
#ifdef BIOSKETCH_HAVE_SYSTEMD
  sd_notify(0, "WATCHDOG=1");
#endif
}

}  // namespace bs
