#include "platform/libinput_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <algorithm>

#include <libinput.h>
#include <libudev.h>

#include "core/log.hpp"

namespace bs {

// The C callbacks reach the source's private members through this.
struct LibinputSourceAccess {
  static void note_open_error(LibinputSource* s, std::string m, int err) {
    s->m_last_open_errno = err;
    if (s->m_open_errors.size() < 16) s->m_open_errors.push_back(std::move(m));
  }
};

namespace {

int open_restricted(const char* path, int flags, void* user_data) {
  const int fd = ::open(path, flags | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    LibinputSourceAccess::note_open_error(static_cast<LibinputSource*>(user_data),
                                          std::string(path) + ": " + std::strerror(err), err);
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

std::uint32_t device_index(libinput_device* device) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(libinput_device_get_user_data(device)));
}

std::string value_or(const char* v, const char* fallback) { return v ? v : fallback; }

// A tablet's pen device: udev's input_id marks tablets ID_INPUT_TABLET, and their pad
// (the buttons and rings on the tablet's frame, a separate node) also ID_INPUT_TABLET_PAD.
bool is_tablet_pen_node(udev_device* d) {
  const char* node = udev_device_get_devnode(d);
  const char* sysname = udev_device_get_sysname(d);
  return node && sysname && std::strncmp(sysname, "event", 5) == 0 &&
         value_or(udev_device_get_property_value(d, "ID_INPUT_TABLET"), "") == "1" &&
         value_or(udev_device_get_property_value(d, "ID_INPUT_TABLET_PAD"), "") != "1";
}

std::string device_name(udev_device* d) {
  udev_device* parent = udev_device_get_parent(d);  // the input device holds the name
  const char* name = parent ? udev_device_get_sysattr_value(parent, "name") : nullptr;
  return name ? name : "tablet";
}

std::uint64_t monotonic_usec() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // libinput's event clock
  return std::uint64_t(ts.tv_sec) * 1'000'000u + std::uint64_t(ts.tv_nsec) / 1000u;
}

}  // namespace

bool LibinputSource::wanted(libinput_device* device) const {
  if (libinput_device_has_capability(device, LIBINPUT_DEVICE_CAP_TABLET_TOOL)) return true;
  return m_mode == LibinputDevices::pens_and_touch &&
         libinput_device_has_capability(device, LIBINPUT_DEVICE_CAP_TOUCH);
}

std::expected<std::unique_ptr<LibinputSource>, std::string> LibinputSource::open(
    const LibinputSourceSettings& settings) {
  std::unique_ptr<LibinputSource> s(new LibinputSource());
  s->m_mode = settings.devices;
  s->m_seat = settings.seat;
  s->m_udev = udev_new();
  if (!s->m_udev) return std::unexpected(std::string("libinput: cannot create a udev context (udev_new failed)"));

  if (settings.devices == LibinputDevices::pens_only) {
    s->m_libinput = libinput_path_create_context(&kInterface, s.get());
    if (!s->m_libinput) return std::unexpected(std::string("libinput: cannot create a context"));
    libinput_log_set_handler(s->m_libinput, log_handler);
    libinput_log_set_priority(s->m_libinput, LIBINPUT_LOG_PRIORITY_ERROR);
    // Hotplug: a tablet plugged in later, or one that becomes readable (the uaccess rule
    // applied by `udevadm trigger` arrives as a "change").
    s->m_monitor = udev_monitor_new_from_netlink(s->m_udev, "udev");
    if (s->m_monitor && (udev_monitor_filter_add_match_subsystem_devtype(s->m_monitor, "input", nullptr) != 0 ||
                         udev_monitor_enable_receiving(s->m_monitor) != 0)) {
      udev_monitor_unref(s->m_monitor);
      s->m_monitor = nullptr;
    }
    if (!s->m_monitor) log::info("pen tablet: no udev monitor; a tablet plugged in later is not seen");
    udev_enumerate* e = udev_enumerate_new(s->m_udev);
    if (e) {
      udev_enumerate_add_match_subsystem(e, "input");
      udev_enumerate_add_match_property(e, "ID_INPUT_TABLET", "1");
      udev_enumerate_scan_devices(e);
      for (udev_list_entry* it = udev_enumerate_get_list_entry(e); it; it = udev_list_entry_get_next(it)) {
        if (udev_device* d = udev_device_new_from_syspath(s->m_udev, udev_list_entry_get_name(it))) {
          s->add_tablet(d);
          udev_device_unref(d);
        }
      }
      udev_enumerate_unref(e);
    }
    s->poll();  // the device-added events
    if (s->m_devices == 0 && s->m_denied.empty()) {
      if (::access("/run/udev/control", F_OK) != 0)
        log::warn("pen tablet: udevd does not seem to run (no /run/udev/control), so no tablet can be "
                  "found; pressure and eraser unavailable, using SDL's mouse");
      else
        log::info("pen tablet: none connected; using SDL's mouse until one is" +
                  std::string(s->m_monitor ? "" : " (restart the app after plugging one in)"));
    }
    return s;
  }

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
  for (auto& [node, device] : m_path_devices) libinput_device_unref(device);
  if (m_libinput) libinput_unref(m_libinput);
  if (m_monitor) udev_monitor_unref(m_monitor);
  if (m_udev) udev_unref(m_udev);
}

int LibinputSource::fd() const { return m_libinput ? libinput_get_fd(m_libinput) : -1; }

void LibinputSource::add_tablet(udev_device* d) {
  if (!is_tablet_pen_node(d)) return;
  // The path backend ignores seats; keep to ours as the udev backend would.
  if (value_or(udev_device_get_property_value(d, "ID_SEAT"), "seat0") != m_seat) return;
  const std::string node = udev_device_get_devnode(d);
  auto known = [&](const auto& entry) { return entry.first == node; };
  if (std::any_of(m_path_devices.begin(), m_path_devices.end(), known)) return;
  m_last_open_errno = 0;
  libinput_device* device = libinput_path_add_device(m_libinput, node.c_str());
  if (!device) {
    const bool denied = m_last_open_errno == EACCES || m_last_open_errno == EPERM;
    if (std::find(m_denied.begin(), m_denied.end(), node) != m_denied.end()) return;  // said already
    m_denied.push_back(node);
    if (denied)
      log::warn("pen tablet \"" + device_name(d) + "\" (" + node + "): no access to /dev/input (add yourself " +
                "to group input, or install deploy/udev/70-biosketch-input.rules with " +
                "deploy/install-tablet-access.sh); pressure and eraser unavailable, using SDL's mouse");
    else
      log::warn("pen tablet \"" + device_name(d) + "\" (" + node + "): libinput cannot use it" +
                (m_last_open_errno ? std::string(" (") + std::strerror(m_last_open_errno) + ")" : std::string()) +
                "; pressure and eraser unavailable, using SDL's mouse");
    return;
  }
  m_denied.erase(std::remove(m_denied.begin(), m_denied.end(), node), m_denied.end());
  if (!libinput_device_has_capability(device, LIBINPUT_DEVICE_CAP_TABLET_TOOL)) {
    libinput_path_remove_device(device);  // not a pen after all (its DEVICE_ADDED is ignored)
    return;
  }
  m_path_devices.emplace_back(node, libinput_device_ref(device));
}

void LibinputSource::read_udev_monitor() {
  if (!m_monitor) return;
  // The monitor's socket does not block: this returns null once nothing is pending.
  while (udev_device* d = udev_monitor_receive_device(m_monitor)) {
    const std::string action = value_or(udev_device_get_action(d), "");
    const char* node = udev_device_get_devnode(d);
    if (action == "remove" && node) {
      m_denied.erase(std::remove(m_denied.begin(), m_denied.end(), std::string(node)), m_denied.end());
      for (auto& [n, device] : m_path_devices)
        if (n == node) libinput_path_remove_device(device);  // DEVICE_REMOVED forgets it
    } else if (action == "add" || action == "change") {
      add_tablet(d);
    }
    udev_device_unref(d);
  }
}

void LibinputSource::log_warnings() {
  for (const std::string& w : m_translator.take_warnings()) log::warn("libinput: " + w);
}

void LibinputSource::set_placement(const TabletPlacement& placement) {
  m_translator.set_placement(placement);
  log_warnings();
}

bool LibinputSource::pen_owns_pointer() const { return m_translator.pen_owns_pointer(monotonic_usec()); }

std::vector<PointerEvent> LibinputSource::poll() {
  std::vector<PointerEvent> out;
  if (!m_libinput) return out;
  read_udev_monitor();
  if (libinput_dispatch(m_libinput) != 0) {
    log::warn("libinput: dispatch failed");
    return out;
  }
  while (libinput_event* event = libinput_get_event(m_libinput)) {
    handle(event, out);
    libinput_event_destroy(event);
  }
  log_warnings();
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
        log::info(std::string(m_mode == LibinputDevices::pens_only ? "pen tablet: using " : "libinput: using ") +
                  libinput_device_get_name(device) + " (pressure, tilt and eraser through libinput)");
      }
      return;
    case LIBINPUT_EVENT_DEVICE_REMOVED: {
      if (wanted(device)) {
        if (m_devices > 0) --m_devices;
        m_translator.device_removed(device_index(device), out);
        log::info(std::string("libinput: ") + libinput_device_get_name(device) + " removed");
      }
      auto same = [device](const auto& entry) { return entry.second == device; };
      auto it = std::find_if(m_path_devices.begin(), m_path_devices.end(), same);
      if (it != m_path_devices.end()) {
        libinput_device_unref(it->second);
        m_path_devices.erase(it);
      }
      return;
    }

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
      // Width and height 1: [0,1] of the area the tablet covers (libinput maps the
      // tablet's whole active area onto it, calibration applied, aspect not kept; the
      // transform is linear, so this times the area's size is get_x_transformed with
      // that size). LibinputTranslator places it on the window.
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
