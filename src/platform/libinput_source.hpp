#pragma once
// LibinputSource: pen (tablet tool) and touch input straight from the kernel through
// libinput, where SDL2 gives no pen pressure, tilt or eraser (SDL2 has no pen API).
// This is the thin, untestable-here half of the adapter: it opens the devices, copies
// each event's fields into the plain structs of input/libinput_translate.hpp and lets
// LibinputTranslator (tested with fake events) make the PointerEvents, place them on the
// window and decide when the pen owns the system pointer.
//
// Two ways to open devices (LibinputDevices):
//   pens_and_touch  a kiosk board with no desktop: libinput on the udev seat, using every
//                   tablet and touchscreen on it (libinput follows hotplug itself).
//   pens_only       a desktop (X11, Wayland): the compositor owns mouse, keyboard and
//                   touchscreen and SDL delivers them; this opens only the tablets' pen
//                   devices (udev ID_INPUT_TABLET, not the pads), one by one through
//                   libinput's path backend, and follows hotplug with a udev monitor. No
//                   keyboard is ever opened. Reading a device does not grab it: the
//                   compositor goes on seeing the pen as well.
//
// Needs read access to /dev/input/event* (group "input", the uaccess rule in deploy/udev,
// or a seat manager) and udevd running (libinput uses udev's device properties). On a
// board open() explains what is missing instead of failing later; on a desktop it
// succeeds with no usable tablet (one may be plugged in or made readable later) and logs
// a one-line notice for each tablet it may not read. The header names no libinput type,
// so the app includes it without libinput's headers.
//
// Link: PkgConfig::LIBINPUT PkgConfig::LIBUDEV.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "input/libinput_translate.hpp"
#include "input/pointer_event.hpp"

struct libinput;
struct libinput_device;
struct libinput_event;
struct udev;
struct udev_device;
struct udev_monitor;

namespace bs {

enum class LibinputDevices : std::uint8_t { pens_and_touch, pens_only };

struct LibinputSourceSettings {
  std::string seat = "seat0";
  LibinputDevices devices = LibinputDevices::pens_and_touch;
};

class LibinputSource {
public:
  static std::expected<std::unique_ptr<LibinputSource>, std::string> open(
      const LibinputSourceSettings& settings = {});
  ~LibinputSource();
  LibinputSource(const LibinputSource&) = delete;
  LibinputSource& operator=(const LibinputSource&) = delete;

  // File descriptor that becomes readable when libinput has events pending (for
  // poll/epoll; pens_only also watches udev, which poll() reads without blocking).
  int fd() const;
  // Reads every pending event without blocking; returns the pointer events they make.
  std::vector<PointerEvent> poll();
  // Tablet-tool (and on a board touch) devices currently open.
  std::size_t device_count() const { return m_devices; }

  // Where the window lies on the area the tablet covers (see TabletPlacement); for the
  // events poll() reads from now on. A bad placement is refused with a warning.
  void set_placement(const TabletPlacement& placement);
  // Whether the system pointer is the pen's now, so that SDL's mouse events are its
  // duplicates (LibinputTranslator::pen_owns_pointer on the monotonic clock).
  bool pen_owns_pointer() const;

private:
  LibinputSource() = default;
  void handle(libinput_event* event, std::vector<PointerEvent>& out);
  bool wanted(libinput_device* device) const;
  // pens_only: the udev side.
  void add_tablet(udev_device* device);
  void read_udev_monitor();
  void log_warnings();

  LibinputDevices m_mode = LibinputDevices::pens_and_touch;
  std::string m_seat;
  udev* m_udev = nullptr;
  udev_monitor* m_monitor = nullptr;
  libinput* m_libinput = nullptr;
  LibinputTranslator m_translator;
  std::uint32_t m_next_device = 1;
  std::size_t m_devices = 0;
  std::vector<std::string> m_open_errors;  // filled by open_restricted
  int m_last_open_errno = 0;               // of the last open that failed
  // pens_only: the devices added through the path backend (referenced), by device node,
  // and the nodes already reported as unreadable (one notice each).
  std::vector<std::pair<std::string, libinput_device*>> m_path_devices;
  std::vector<std::string> m_denied;
  friend struct LibinputSourceAccess;
};

}  // namespace bs
