#include "io/trace_file.hpp"

#include "core/atomic_file.hpp"
#include "core/log.hpp"
#include "core/read_file.hpp"

namespace bs {

std::expected<Trace, JsonError> load_trace(const std::filesystem::path& path, const ActionRegistry& actions) {
  std::string label = path.filename().string();
  if (label.empty()) label = "trace";
  auto text = read_file_capped(path, kMaxTraceBytes);
  if (!text) return std::unexpected(JsonError{label, {}, std::move(text.error())});
  return parse_trace(*text, label, actions);
}

std::expected<void, std::string> save_trace(const std::filesystem::path& path, const Trace& trace,
                                            const ActionRegistry& actions) {
  return write_file_atomic(path, serialize_trace(trace, actions));
}

TraceFileRecorder::TraceFileRecorder(std::filesystem::path path, glm::ivec2 view, std::uint64_t seed,
                                     const ActionRegistry& actions, TraceFileSettings settings)
    : m_path(std::move(path)), m_settings(settings), m_recorder(view, seed, actions) {}

TraceFileRecorder::~TraceFileRecorder() {
  if (!dirty()) return;
  if (auto r = flush(); !r) log::error("trace recorder: final save failed: " + r.error());
}

std::expected<void, std::string> TraceFileRecorder::flush() {
  const std::size_t events = m_recorder.trace().events.size();
  auto r = write_file_atomic(m_path, m_recorder.text());
  if (r) m_saved_events = events;
  return r;
}

std::expected<void, std::string> TraceFileRecorder::maybe_flush(double sim_time) {
  if (!dirty() || m_settings.flush_interval <= 0.0) return {};
  if (!(sim_time - m_last_flush >= m_settings.flush_interval)) return {};
  m_last_flush = sim_time;
  return flush();
}

}  // namespace bs
