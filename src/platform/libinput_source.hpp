#pragma once
// LibinputSource: pen (tablet tool) and touch input straight from the kernel through
// libinput, for boards where SDL2 gives no pen pressure or tilt (SDL2 has no pen API).
// This is the thin, untestable-here half of the adapter: it opens libinput on a udev
// seat, copies each event's fields into the plain structs of input/libinput_translate.hpp
// and lets LibinputTranslator (tested with fake events) make the PointerEvents.
//
// Needs read access to /dev/input/event* (group "input", or a seat manager) and udevd
// running (libinput uses udev's device properties); without them open() explains what
// is missing instead of failing later. The header names no libinput type, so the app
// includes it without libinput's headers.
//
// Link: PkgConfig::LIBINPUT PkgConfig::LIBUDEV.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <memory>
#include <string>
#include <vector>

#include "input/libinput_translate.hpp"
#include "input/pointer_event.hpp"

struct libinput;
struct libinput_event;
struct udev;

namespace bs {

struct LibinputSourceSettings {
  std::string seat = "seat0";
};

class LibinputSource {
public:
  static std::expected<std::unique_ptr<LibinputSource>, std::string> open(
      const LibinputSourceSettings& settings = {});
  ~LibinputSource();
  LibinputSource(const LibinputSource&) = delete;
  LibinputSource& operator=(const LibinputSource&) = delete;

  // File descriptor that becomes readable when events are pending (for poll/epoll).
  int fd() const;
  // Reads every pending event without blocking; returns the pointer events they make.
  std::vector<PointerEvent> poll();
  // Tablet-tool and touch devices currently present on the seat.
  std::size_t device_count() const { return m_devices; }

private:
  LibinputSource() = default;
  void handle(libinput_event* event, std::vector<PointerEvent>& out);

  udev* m_udev = nullptr;
  libinput* m_libinput = nullptr;
  LibinputTranslator m_translator;
  std::uint32_t m_next_device = 1;
  std::size_t m_devices = 0;
  std::vector<std::string> m_open_errors;  // filled by open_restricted
  friend struct LibinputSourceAccess;
};

}  // namespace bs
