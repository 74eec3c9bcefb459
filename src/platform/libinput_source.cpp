#include "platform/libinput_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <libinput.h>
#include <libudev.h>

#include "core/log.hpp"

namespace bs {

// The C callbacks reach the source's private members through this.
struct LibinputSourceAccess {
  static void note_open_error(LibinputSource* s, std::string m) {
    if (s->m_open_errors.size() < 16) s->m_open_errors.push_back(std::move(m));
  }
};

namespace {

int open_restricted(const char* path, int flags, void* user_data) {
  const int fd = ::open(path, flags | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    LibinputSourceAccess::note_open_error(static_cast<LibinputSource*>(user_data),
                                          std::string(path) + ": " + std::strerror(err));
    return -err;
  }
  return fd;
}

void close_restricted(int fd, void*) { ::close(fd); }

const libinput_interface kInterface = {open_restricted, close_restricted};

void log_handler(libinput*, libinput_log_priority priority, const char* format, va_list args) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, format, args);
  std::string m = std::string("libinput: ") + buf;
  while (!m.empty() && m.back() == '\n') m.pop_back();
  if (priority >= LIBINPUT_LOG_PRIORITY_ERROR) log::error(m);
  else if (priority >= LIBINPUT_LOG_PRIORITY_INFO) log::info(m);
  else log::debug(m);
}

bool wanted(libinput_device* device) {
  return libinput_device_has_capability(device, LIBINPUT_DEVICE_CAP_TABLET_TOOL) ||
         libinput_device_has_capability(device, LIBINPUT_DEVICE_CAP_TOUCH);
}

std::uint32_t device_index(libinput_device* device) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(libinput_device_get_user_data(device)));
}

}  // namespace

std::expected<std::unique_ptr<LibinputSource>, std::string> LibinputSource::open(
    const LibinputSourceSettings& settings) {
  std::unique_ptr<LibinputSource> s(new LibinputSource());
  s->m_udev = udev_new();
  if (!s->m_udev) return std::unexpected(std::string("libinput: cannot create a udev context (udev_new failed)"));
  s->m_libinput = libinput_udev_create_context(&kInterface, s.get(), s->m_udev);
  if (!s->m_libinput) return std::unexpected(std::string("libinput: cannot create a udev-based context"));
  libinput_log_set_handler(s->m_libinput, log_handler);
  libinput_log_set_priority(s->m_libinput, LIBINPUT_LOG_PRIORITY_ERROR);
  if (libinput_udev_assign_seat(s->m_libinput, settings.seat.c_str()) != 0)
    return std::unexpected("libinput: cannot assign seat \"" + settings.seat +
                           "\" (is udevd running? is this a seat on this machine?)");
  // The initial device-added events arrive on the first dispatch.
  s->poll();
  if (s->m_devices == 0) {
    if (!s->m_open_errors.empty())
      return std::unexpected("libinput: no tablet or touch device could be opened on " + settings.seat +
                             "; first failure: " + s->m_open_errors.front() +
                             " (the user needs read access to /dev/input: group \"input\" or a seat manager)");
    if (::access("/run/udev/control", F_OK) != 0)
      return std::unexpected("libinput: no tablet or touch device on " + settings.seat +
                             ", and udevd does not seem to run (no /run/udev/control); libinput "
                             "finds devices through udev");
    log::warn("libinput: no tablet or touch device on " + settings.seat + " yet; waiting for hotplug");
  }
  return s;
}

LibinputSource::~LibinputSource() {
  if (m_libinput) libinput_unref(m_libinput);
  if (m_udev) udev_unref(m_udev);
}

int LibinputSource::fd() const { return m_libinput ? libinput_get_fd(m_libinput) : -1; }

std::vector<PointerEvent> LibinputSource::poll() {
  std::vector<PointerEvent> out;
  if (!m_libinput) return out;
  if (libinput_dispatch(m_libinput) != 0) {
    log::warn("libinput: dispatch failed");
    return out;
  }
  while (libinput_event* event = libinput_get_event(m_libinput)) {
    handle(event, out);
    libinput_event_destroy(event);
  }
  for (const std::string& w : m_translator.take_warnings()) log::warn("libinput: " + w);
  return out;
}

void LibinputSource::handle(libinput_event* event, std::vector<PointerEvent>& out) {
  const libinput_event_type type = libinput_event_get_type(event);
  libinput_device* device = libinput_event_get_device(event);
  switch (type) {
    case LIBINPUT_EVENT_DEVICE_ADDED:
      if (wanted(device)) {
        libinput_device_set_user_data(device, reinterpret_cast<void*>(std::uintptr_t(m_next_device++)));
        ++m_devices;
        log::info(std::string("libinput: using ") + libinput_device_get_name(device));
      }
      return;
    case LIBINPUT_EVENT_DEVICE_REMOVED:
      if (wanted(device) && m_devices > 0) --m_devices;
      return;

    case LIBINPUT_EVENT_TABLET_TOOL_AXIS:
    case LIBINPUT_EVENT_TABLET_TOOL_PROXIMITY:
    case LIBINPUT_EVENT_TABLET_TOOL_TIP:
    case LIBINPUT_EVENT_TABLET_TOOL_BUTTON: {
      libinput_event_tablet_tool* t = libinput_event_get_tablet_tool_event(event);
      libinput_tablet_tool* tool = libinput_event_tablet_tool_get_tool(t);
      RawTabletTool raw;
      switch (type) {
        case LIBINPUT_EVENT_TABLET_TOOL_PROXIMITY:
          raw.kind = libinput_event_tablet_tool_get_proximity_state(t) ==
                             LIBINPUT_TABLET_TOOL_PROXIMITY_STATE_IN
                         ? RawTabletKind::proximity_in
                         : RawTabletKind::proximity_out;
          break;
        case LIBINPUT_EVENT_TABLET_TOOL_TIP:
          raw.kind = libinput_event_tablet_tool_get_tip_state(t) == LIBINPUT_TABLET_TOOL_TIP_DOWN
                         ? RawTabletKind::tip_down
                         : RawTabletKind::tip_up;
          break;
        case LIBINPUT_EVENT_TABLET_TOOL_BUTTON:
          raw.kind = RawTabletKind::button;
          raw.button = libinput_event_tablet_tool_get_button(t);
          raw.button_pressed = libinput_event_tablet_tool_get_button_state(t) ==
                               LIBINPUT_BUTTON_STATE_PRESSED;
          break;
        default:
          raw.kind = RawTabletKind::axis;
          break;
      }
      // Width and height 1: libinput maps the tablet onto the output and normalises.
      raw.x = libinput_event_tablet_tool_get_x_transformed(t, 1);
      raw.y = libinput_event_tablet_tool_get_y_transformed(t, 1);
      raw.has_pressure = libinput_tablet_tool_has_pressure(tool) != 0;
      if (raw.has_pressure) raw.pressure = libinput_event_tablet_tool_get_pressure(t);
      raw.has_tilt = libinput_tablet_tool_has_tilt(tool) != 0;
      if (raw.has_tilt) {
        raw.tilt_x = libinput_event_tablet_tool_get_tilt_x(t);
        raw.tilt_y = libinput_event_tablet_tool_get_tilt_y(t);
      }
      raw.eraser = libinput_tablet_tool_get_type(tool) == LIBINPUT_TABLET_TOOL_TYPE_ERASER;
      raw.time_usec = libinput_event_tablet_tool_get_time_usec(t);
      raw.tool_serial = libinput_tablet_tool_get_serial(tool);
      raw.device = device_index(device);
      m_translator.translate(raw, out);
      return;
    }

    case LIBINPUT_EVENT_TOUCH_DOWN:
    case LIBINPUT_EVENT_TOUCH_MOTION:
    case LIBINPUT_EVENT_TOUCH_UP:
    case LIBINPUT_EVENT_TOUCH_CANCEL:
    case LIBINPUT_EVENT_TOUCH_FRAME: {
      libinput_event_touch* t = libinput_event_get_touch_event(event);
      RawTouch raw;
      raw.time_usec = libinput_event_touch_get_time_usec(t);
      switch (type) {
        case LIBINPUT_EVENT_TOUCH_DOWN: raw.kind = RawTouchKind::down; break;
        case LIBINPUT_EVENT_TOUCH_MOTION: raw.kind = RawTouchKind::motion; break;
        case LIBINPUT_EVENT_TOUCH_UP: raw.kind = RawTouchKind::up; break;
        case LIBINPUT_EVENT_TOUCH_CANCEL: raw.kind = RawTouchKind::cancel; break;
        default: raw.kind = RawTouchKind::frame; break;
      }
      if (raw.kind != RawTouchKind::frame) raw.slot = libinput_event_touch_get_seat_slot(t);
      // Only down and motion carry coordinates (libinput logs a bug for the others).
      if (raw.kind == RawTouchKind::down || raw.kind == RawTouchKind::motion) {
        raw.x = libinput_event_touch_get_x_transformed(t, 1);
        raw.y = libinput_event_touch_get_y_transformed(t, 1);
      }
      m_translator.translate(raw, out);
      return;
    }

    default:
      return;  // keyboards, mice and touchpads come through SDL
  }
}

}  // namespace bs
