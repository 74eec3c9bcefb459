# Device-neutral input: events, the action registry, traces in memory (parse, serialize,
# validate, record, replay), palm rejection, gestures and the pure half of the libinput
# adapter. No SDL, GL or libinput, and no files: trace files are io/trace_file.hpp.
add_library(bs_input
  pointer_event.cpp
  actions.cpp
  trace_validator.cpp
  trace.cpp
  trace_recorder.cpp
  trace_player.cpp
  palm_filter.cpp
  gestures.cpp
  libinput_translate.cpp
)
target_link_libraries(bs_input PUBLIC bs_core)
