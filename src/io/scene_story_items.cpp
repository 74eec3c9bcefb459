// The file form of the story's elements (model/story.hpp): trajectories drawn with the
// arrow tool, random motions and timeline events with the state they recorded. See
// io/scene_items.hpp and docs/scene-format.md.
#include <cmath>
#include <unordered_map>
#include <utility>

#include "core/number_text.hpp"
#include "io/scene_file.hpp"
#include "io/scene_items.hpp"
#include "io/scene_values.hpp"

namespace bs::scene {

namespace {

std::string describe(const ElementRef& e) {
  return "(shape " + std::to_string(e.shape) + ", fill " + std::to_string(e.fill) + ", clone " +
         std::to_string(e.clone) + ")";
}

std::string vec_text(glm::vec3 v) {
  std::string s;
  put(s, v);
  return s;
}

// ---- trajectories ---------------------------------------------------------------------

class TrajectorySampleReader final : public ItemReader {  // trajectories[i].samples[k]
public:
  std::vector<TrajectorySample> out;
  Member member(std::string_view key) override { return value_member_if(key, {"t", "d"}); }
  void finish(const JsonCursor& o) override {
    TrajectorySample s;
    const JsonCursor t = o.at("t");
    s.t = t.number_in(0.0, kMaxSceneTrajectorySeconds);
    s.d = o.at("d").vec3();
    if (out.empty()) {
      // The motion is relative: it starts where the element is, at the start of the arrow.
      if (s.t != 0.0) t.fail(format_double(s.t) + " is not 0 (a trajectory's first sample is at time 0)");
      if (s.d != glm::vec3(0.0f))
        o.fail_at("d", vec_text(s.d) + " is not [0,0,0] (a trajectory's first sample is where the motion starts)");
    } else if (!(s.t > out.back().t)) {
      t.fail(format_double(s.t) + " is not after the previous sample's " + format_double(out.back().t) +
             " (times strictly increase)");
    }
    out.push_back(s);
  }
};

class TrajectoryReader final : public ItemReader {  // trajectories[i]
public:
  explicit TrajectoryReader(std::vector<Trajectory>& out) : m_out(out) {}
  Member member(std::string_view key) override {
    if (key == "samples") return stream_member(m_samples);
    return value_member_if(key, {"id", "element", "event", "start", "origin", "revision"});
  }
  void begin() override { m_samples.out.clear(); }
  void finish(const JsonCursor& o) override {
    Trajectory t;
    t.id = id_at(o.at("id"));
    t.element = element_ref_at(o.at("element"));
    t.event = id_or_zero_at(o.at("event"));
    t.start = o.at("start").integer(0, kMaxSceneStoryStep);
    t.origin = o.at("origin").vec3();
    t.revision = o.at("revision").unsigned_integer();
    o.at("samples");
    if (m_samples.out.empty()) o.fail_at("samples", "empty (a trajectory starts with its sample at time 0)");
    t.samples = std::move(m_samples.out);
    m_out.push_back(std::move(t));
  }

private:
  std::vector<Trajectory>& m_out;
  TrajectorySampleReader m_samples;
};

// ---- random motion --------------------------------------------------------------------

class MotionReader final : public ItemReader {  // motions[i]
public:
  explicit MotionReader(std::vector<RandomMotion>& out) : m_out(out) {}
  Member member(std::string_view key) override {
    return value_member_if(key, {"id", "shape", "speed", "range", "seed", "revision"});
  }
  void finish(const JsonCursor& o) override {
    RandomMotion m;
    m.id = id_at(o.at("id"));
    m.shape = id_at(o.at("shape"));
    m.speed = o.at("speed").non_negative_float();
    m.range = o.at("range").non_negative_float();
    m.seed = o.at("seed").unsigned_integer();
    m.revision = o.at("revision").unsigned_integer();
    m_out.push_back(m);
  }

private:
  std::vector<RandomMotion>& m_out;
};

// ---- events ---------------------------------------------------------------------------

class StateReader final : public ItemReader {  // events[i].recorded.elements[k]
public:
  std::vector<std::pair<ElementRef, ElementState>> out;
  Member member(std::string_view key) override {
    return value_member_if(key, {"element", "offset", "rotation", "scale", "opacity", "visible", "wander", "velocity"});
  }
  void finish(const JsonCursor& o) override {
    const JsonCursor element = o.at("element");
    const ElementRef e = element_ref_at(element);
    // StoryState::find looks elements up by binary search.
    if (!out.empty() && !(out.back().first < e))
      element.fail(describe(e) + " is not after the previous state's " + describe(out.back().first) +
                   " (states are sorted by element, one each)");
    ElementState s;
    s.offset = o.at("offset").vec3();
    s.rotation = rotation_at(o.at("rotation"));
    s.scale = o.at("scale").non_negative_float();
    s.opacity = o.at("opacity").float_in(0.0f, 1.0f);
    s.visible = o.at("visible").boolean();
    s.wander = o.at("wander").vec3();
    s.velocity = o.at("velocity").vec3();
    out.emplace_back(e, s);
  }
};

class RecordedReader final : public ItemReader {  // events[i].recorded
public:
  StoryState out;
  Member member(std::string_view key) override {
    if (key == "elements") return stream_member(m_states);
    return value_member_if(key, {"step"});
  }
  void begin() override { m_states.out.clear(); }
  void finish(const JsonCursor& o) override {
    out.step = o.at("step").integer(0, kMaxSceneStoryStep);
    o.at("elements");
    out.elements = std::move(m_states.out);
    m_states.out.clear();
  }

private:
  StateReader m_states;
};

class EventReader final : public ItemReader {  // events[i]
public:
  explicit EventReader(std::vector<StoryEvent>& out) : m_out(out) {}
  Member member(std::string_view key) override {
    if (key == "recorded") return item_member(m_recorded);
    return value_member_if(key, {"id", "step", "label", "revision"});
  }
  void begin() override { m_recorded.out = StoryState(); }
  void finish(const JsonCursor& o) override {
    StoryEvent e;
    e.id = id_at(o.at("id"));
    e.step = o.at("step").integer(0, kMaxSceneStoryStep);
    const JsonCursor label = o.at("label");
    e.label = label.string();
    if (e.label.size() > kMaxSceneLabelBytes)
      label.fail("longer than " + std::to_string(kMaxSceneLabelBytes) + " bytes");
    e.revision = o.at("revision").unsigned_integer();
    const JsonCursor recorded = o.at("recorded");
    if (m_recorded.out.step != e.step)
      recorded.fail_at("step", std::to_string(m_recorded.out.step) + " is not the event's step " +
                                   std::to_string(e.step) + " (an event records the state at its own time)");
    e.recorded = std::move(m_recorded.out);
    m_recorded.out = StoryState();
    m_out.push_back(std::move(e));
  }

private:
  std::vector<StoryEvent>& m_out;
  RecordedReader m_recorded;
};

// The shape (and the fill, for a clone) an element reference names exist. A clone's index
// is not checked: clones are derived, and a filling run again may place fewer of them (the
// story then simply has no such element).
void check_element(const DocumentIds& ids, const ElementRef& e, const std::string& place) {
  if (!ids.has<Shape>(e.shape))
    throw JsonError{{}, join_json_place(place, "shape"), "shape " + std::to_string(e.shape) + " does not exist"};
  if (e.fill && !ids.has<ContainerFill>(e.fill))
    throw JsonError{{}, join_json_place(place, "fill"), "fill " + std::to_string(e.fill) + " does not exist"};
}

}  // namespace

// ---- writing --------------------------------------------------------------------------

void put(std::string& out, const Trajectory& t) {
  out += "{\"id\":" + std::to_string(t.id) + ",\"element\":";
  put(out, t.element);
  out += ",\"event\":" + std::to_string(t.event) + ",\"start\":" + std::to_string(t.start) + ",\"origin\":";
  put(out, t.origin);
  out += ",\"revision\":" + std::to_string(t.revision) + ",\"samples\":[";
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    out += i ? ",\n {\"t\":" : "\n {\"t\":";
    put(out, t.samples[i].t);
    out += ",\"d\":";
    put(out, t.samples[i].d);
    out += '}';
  }
  out += "]}";
}

void put(std::string& out, const RandomMotion& m) {
  out += "{\"id\":" + std::to_string(m.id) + ",\"shape\":" + std::to_string(m.shape) + ",\"speed\":";
  put(out, m.speed);
  out += ",\"range\":";
  put(out, m.range);
  out += ",\"seed\":" + std::to_string(m.seed) + ",\"revision\":" + std::to_string(m.revision) + "}";
}

void put(std::string& out, const StoryEvent& e) {
  out += "{\"id\":" + std::to_string(e.id) + ",\"step\":" + std::to_string(e.step) + ",\"label\":";
  put_string(out, e.label);
  out += ",\"revision\":" + std::to_string(e.revision) +
         ",\"recorded\":{\"step\":" + std::to_string(e.recorded.step) + ",\"elements\":[";
  for (std::size_t i = 0; i < e.recorded.elements.size(); ++i) {
    const auto& [ref, s] = e.recorded.elements[i];
    out += i ? ",\n {\"element\":" : "\n {\"element\":";
    put(out, ref);
    out += ",\"offset\":";
    put(out, s.offset);
    out += ",\"rotation\":";
    put(out, s.rotation);
    out += ",\"scale\":";
    put(out, s.scale);
    out += ",\"opacity\":";
    put(out, s.opacity);
    out += s.visible ? ",\"visible\":true" : ",\"visible\":false";
    out += ",\"wander\":";
    put(out, s.wander);
    out += ",\"velocity\":";
    put(out, s.velocity);
    out += '}';
  }
  out += "]}}";
}

// ---- reading --------------------------------------------------------------------------

std::unique_ptr<ItemReader> element_reader(std::vector<Trajectory>& out) {
  return std::make_unique<TrajectoryReader>(out);
}
std::unique_ptr<ItemReader> element_reader(std::vector<RandomMotion>& out) {
  return std::make_unique<MotionReader>(out);
}
std::unique_ptr<ItemReader> element_reader(std::vector<StoryEvent>& out) { return std::make_unique<EventReader>(out); }

void check_references(const DocumentIds& ids, std::string_view list, const std::vector<Trajectory>& trajectories) {
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const Trajectory& t = trajectories[i];
    check_element(ids, t.element, item_place(list, i, "element"));
    // The editor removes an event's trajectories with it, so none is left pointing nowhere.
    if (t.event && !ids.has<StoryEvent>(t.event))
      throw JsonError{{}, item_place(list, i, "event"),
                      "event " + std::to_string(t.event) + " does not exist (0: not attached to an event)"};
  }
}

void check_references(const DocumentIds& ids, std::string_view list, const std::vector<RandomMotion>& motions) {
  std::unordered_map<std::uint32_t, std::size_t> motion_of;  // shape -> its motion's index
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const RandomMotion& m = motions[i];
    if (!ids.has<Shape>(m.shape))
      throw JsonError{{}, item_place(list, i, "shape"), "shape " + std::to_string(m.shape) + " does not exist"};
    // The story applies one random motion per shape; a second would be silently ignored.
    if (auto [it, fresh] = motion_of.emplace(m.shape, i); !fresh)
      throw JsonError{{}, item_place(list, i, "shape"),
                      "shape " + std::to_string(m.shape) + " already has random motion (" +
                          item_place(list, it->second) + ")"};
  }
}

void check_references(const DocumentIds& ids, std::string_view list, const std::vector<StoryEvent>& events) {
  std::unordered_map<std::int64_t, std::size_t> event_at;  // step -> its event's index
  for (std::size_t i = 0; i < events.size(); ++i) {
    const StoryEvent& e = events[i];
    if (auto [it, fresh] = event_at.emplace(e.step, i); !fresh)
      throw JsonError{{}, item_place(list, i, "step"),
                      "step " + std::to_string(e.step) + " is also the step of " + item_place(list, it->second) +
                          " (one event per moment)"};
    for (std::size_t k = 0; k < e.recorded.elements.size(); ++k)
      check_element(ids, e.recorded.elements[k].first,
                    item_place(list, i, "recorded.elements[" + std::to_string(k) + "].element"));
  }
}

std::string_view non_utf8_member(const StoryEvent& e) { return is_valid_utf8(e.label) ? "" : "label"; }

}  // namespace bs::scene
