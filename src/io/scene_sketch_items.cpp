// The file form of the sketch's elements: ink strokes, shapes (painted parts and imported
// assets), fibre fields and container fills. See io/scene_items.hpp and
// docs/scene-format.md.
#include <filesystem>
#include <utility>

#include "core/number_text.hpp"
#include "core/paths.hpp"
#include "io/scene_file.hpp"
#include "io/scene_items.hpp"
#include "io/scene_values.hpp"

namespace bs::scene {

namespace {

// An imported shape's path as it goes into the file: relative to the data root when the
// editor stored data_root()/rel (bundled assets, so a scene survives moving the install),
// otherwise exactly as given. Only a relative form that maps back to the very same
// string is used, so loading gives the saved Shape::asset again.
std::pair<std::string, const char*> asset_in_file(const std::string& asset) {
  const std::filesystem::path root = data_root();
  const std::filesystem::path rel = std::filesystem::path(asset).lexically_relative(root);
  bool inside = !rel.empty() && rel.is_relative() && rel != ".";
  for (const auto& part : rel)
    if (part == "..") inside = false;
  if (inside && (root / rel).string() == asset) return {rel.generic_string(), "data_root"};
  return {asset, "as_given"};
}

// An asset path from the file; see docs/scene-format.md "Imported assets".
std::string asset_at(const JsonCursor& v) {
  if (v.is_null()) return {};
  if (!v.value().is_object()) v.fail("expected null or {\"path\",\"base\"}, got " + describe_json(v.value()));
  const JsonCursor path_value = v.at("path");
  const std::string& path = path_value.string();
  const JsonCursor base_value = v.at("base");
  const std::string& base = base_value.string();
  if (path.empty()) path_value.fail("empty (a painted shape has \"asset\": null)");
  if (path.size() > kMaxSceneAssetPathBytes)
    path_value.fail("longer than " + std::to_string(kMaxSceneAssetPathBytes) + " bytes");
  for (const char c : path)
    if (static_cast<unsigned char>(c) < 0x20) path_value.fail("contains a control character");
  if (base == "as_given") return path;
  if (base != "data_root") base_value.fail(quoted_excerpt(base) + " is not \"data_root\" or \"as_given\"");
  const std::filesystem::path rel(path);
  if (!rel.is_relative()) path_value.fail(quoted_excerpt(path) + " is absolute; a data_root path is relative");
  for (const auto& part : rel)
    if (part == "..") path_value.fail(quoted_excerpt(path) + " leaves the data root (\"..\")");
  return (data_root() / rel).string();
}

// ---- ink ------------------------------------------------------------------------------

class SampleReader final : public ItemReader {  // ink[i].samples[k]
public:
  std::vector<StrokeSample> out;
  Member member(std::string_view key) override { return value_member_if(key, {"pos", "pressure", "time"}); }
  void finish(const JsonCursor& o) override {
    StrokeSample s;
    s.pos = o.at("pos").vec2();
    s.pressure = o.at("pressure").float_in(0.0f, 1.0f);
    s.time = o.at("time").number();
    out.push_back(s);
  }
};

class StrokeReader final : public ItemReader {  // ink[i]
public:
  explicit StrokeReader(std::vector<Stroke>& out) : m_out(out) {}
  Member member(std::string_view key) override {
    if (key == "samples") return stream_member(m_samples);
    return value_member_if(key, {"color", "width"});
  }
  void begin() override { m_samples.out.clear(); }
  void finish(const JsonCursor& o) override {
    Stroke s;
    o.at("samples");
    s.color = color_at(o.at("color"));
    s.width = o.at("width").non_negative_float();
    s.samples = std::move(m_samples.out);
    m_out.push_back(std::move(s));
  }

private:
  std::vector<Stroke>& m_out;
  SampleReader m_samples;
};

// ---- shapes ---------------------------------------------------------------------------

class StampReader final : public ItemReader {  // ...region.stamps[k]
public:
  std::vector<BrushStamp> out;
  Member member(std::string_view key) override { return value_member_if(key, {"center", "radius", "erase"}); }
  void finish(const JsonCursor& o) override {
    BrushStamp s;
    s.center = o.at("center").vec2();
    const JsonCursor radius = o.at("radius");
    const float r = radius.to_float();
    // BrushRegion drops stamps of radius <= 0, so no saved region holds one.
    if (!(r > 0.0f)) radius.fail(format_float(r) + " is not positive");
    s.radius = r;
    s.erase = o.at("erase").boolean();
    out.push_back(s);
  }
};

class RegionReader final : public ItemReader {  // shapes[i].parts[k].region
public:
  BrushRegion out;
  Member member(std::string_view key) override { return key == "stamps" ? stream_member(m_stamps) : Member{}; }
  void begin() override { m_stamps.out.clear(); }
  void finish(const JsonCursor& o) override {
    o.at("stamps");
    out = BrushRegion();
    for (const BrushStamp& s : m_stamps.out) out.add_stamp(s);
    m_stamps.out.clear();
  }

private:
  StampReader m_stamps;
};

class PartReader final : public ItemReader {  // shapes[i].parts[k]
public:
  std::vector<ShapePart> out;
  Member member(std::string_view key) override {
    if (key == "region") return item_member(m_region);
    return value_member_if(key, {"frame", "view_height"});
  }
  void begin() override { m_region.out = BrushRegion(); }
  void finish(const JsonCursor& o) override {
    ShapePart p;
    p.frame = plane_at(o.at("frame"));
    // Optional: files written before it was saved have none (0 = not recorded).
    if (const auto vh = o.find("view_height")) p.view_height = vh->non_negative_float();
    o.at("region");
    p.region = std::move(m_region.out);
    m_region.out = BrushRegion();
    out.push_back(std::move(p));
  }

private:
  RegionReader m_region;
};

class ShapeReader final : public ItemReader {  // shapes[i]
public:
  explicit ShapeReader(std::vector<Shape>& out) : m_out(out) {}
  Member member(std::string_view key) override {
    if (key == "parts") return stream_member(m_parts);
    return value_member_if(key, {"id", "category", "color", "revision", "asset", "asset_offset"});
  }
  void begin() override { m_parts.out.clear(); }
  void finish(const JsonCursor& o) override {
    Shape s;
    s.id = id_at(o.at("id"));
    const JsonCursor category_name = o.at("category");
    const auto category = category_from_name(category_name.string());
    if (!category) category_name.fail(quoted_excerpt(category_name.string()) + " is not a shape category");
    s.category = *category;
    s.color = color_at(o.at("color"));
    s.revision = o.at("revision").unsigned_integer();
    s.asset = asset_at(o.at("asset"));
    s.asset_offset = o.at("asset_offset").vec3();
    o.at("parts");
    s.parts = std::move(m_parts.out);
    m_out.push_back(std::move(s));
  }

private:
  std::vector<Shape>& m_out;
  PartReader m_parts;
};

// ---- fibre fields ---------------------------------------------------------------------

class PointReader final : public ItemReader {  // ...exemplar.strokes[k].points[n], [u, v]
public:
  std::vector<glm::vec2> out;
  JsonShape shape() const override { return JsonShape::array; }
  std::string expected() const override { return "[u, v]"; }
  Member member(std::string_view) override { return {}; }
  void finish(const JsonCursor& o) override { out.push_back(o.vec2()); }
};

class ExemplarStrokeReader final : public ItemReader {  // fibres[i].exemplar.strokes[k]
public:
  std::vector<synth::ExemplarStroke> out;
  Member member(std::string_view key) override {
    if (key == "points") return stream_member(m_points);
    return value_member_if(key, {"color", "width"});
  }
  void begin() override { m_points.out.clear(); }
  void finish(const JsonCursor& o) override {
    synth::ExemplarStroke s;
    o.at("points");
    if (m_points.out.empty()) o.fail_at("points", "empty (an exemplar stroke has at least one point)");
    s.color = color_at(o.at("color"));
    s.width = o.at("width").non_negative_float();
    s.points = std::move(m_points.out);
    out.push_back(std::move(s));
  }

private:
  PointReader m_points;
};

class ExemplarReader final : public ItemReader {  // fibres[i].exemplar
public:
  synth::Exemplar out;
  Member member(std::string_view key) override {
    if (key == "strokes") return stream_member(m_strokes);
    return value_member_if(key, {"frame_min", "frame_max"});
  }
  void begin() override { m_strokes.out.clear(); }
  void finish(const JsonCursor& o) override {
    synth::Exemplar e;
    e.frame_min = o.at("frame_min").vec2();
    e.frame_max = o.at("frame_max").vec2();
    if (!(e.frame_min.x <= e.frame_max.x && e.frame_min.y <= e.frame_max.y))
      o.fail_at("frame_max", "is below frame_min in x or y");
    o.at("strokes");
    e.strokes = std::move(m_strokes.out);
    out = std::move(e);
  }

private:
  ExemplarStrokeReader m_strokes;
};

class FibreReader final : public ItemReader {  // fibres[i]
public:
  explicit FibreReader(std::vector<FibreField>& out) : m_out(out) {}
  Member member(std::string_view key) override {
    if (key == "exemplar") return item_member(m_exemplar);
    return value_member_if(key, {"id", "plane", "k", "depth", "seed", "synthesized", "revision"});
  }
  void begin() override { m_exemplar.out = synth::Exemplar(); }
  void finish(const JsonCursor& o) override {
    FibreField ff;
    ff.id = id_at(o.at("id"));
    ff.plane = plane_at(o.at("plane"));
    ff.k = o.at("k").float_in(1.0f, 64.0f);  // the range texture.k allows
    ff.depth = o.at("depth").to_float();
    ff.seed = o.at("seed").unsigned_integer();
    ff.synthesized = o.at("synthesized").boolean();
    ff.revision = o.at("revision").unsigned_integer();
    o.at("exemplar");
    ff.exemplar = std::move(m_exemplar.out);
    m_out.push_back(std::move(ff));
  }

private:
  std::vector<FibreField>& m_out;
  ExemplarReader m_exemplar;
};

// ---- container fills ------------------------------------------------------------------

class FillElementReader final : public ItemReader {  // fills[i].elements[k], a bare shape id
public:
  std::vector<std::uint32_t> out;
  JsonShape shape() const override { return JsonShape::scalar; }
  std::string expected() const override { return "a shape id"; }
  Member member(std::string_view) override { return {}; }
  void finish(const JsonCursor& o) override { out.push_back(id_at(o)); }
};

class FillReader final : public ItemReader {  // fills[i]
public:
  explicit FillReader(std::vector<ContainerFill>& out) : m_out(out) {}
  Member member(std::string_view key) override {
    if (key == "elements") return stream_member(m_elements);
    return value_member_if(key, {"id", "container", "seed", "revision"});
  }
  void begin() override { m_elements.out.clear(); }
  void finish(const JsonCursor& o) override {
    ContainerFill fl;
    fl.id = id_at(o.at("id"));
    fl.container = id_at(o.at("container"));
    o.at("elements");
    fl.seed = o.at("seed").unsigned_integer();
    fl.revision = o.at("revision").unsigned_integer();
    fl.elements = std::move(m_elements.out);
    m_out.push_back(std::move(fl));
  }

private:
  std::vector<ContainerFill>& m_out;
  FillElementReader m_elements;
};

}  // namespace

// ---- writing --------------------------------------------------------------------------

void put(std::string& out, const Stroke& s) {
  out += "{\"color\":";
  put(out, s.color);
  out += ",\"width\":";
  put(out, s.width);
  out += ",\"samples\":[";
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    const StrokeSample& p = s.samples[i];
    out += i ? ",\n " : "\n ";
    out += "{\"pos\":";
    put(out, p.pos);
    out += ",\"pressure\":";
    put(out, p.pressure);
    out += ",\"time\":";
    put(out, p.time);
    out += '}';
  }
  out += "]}";
}

void put(std::string& out, const Shape& s) {
  out += "{\"id\":" + std::to_string(s.id) + ",\"category\":";
  put_string(out, category_info(s.category).name);
  out += ",\"color\":";
  put(out, s.color);
  out += ",\"revision\":" + std::to_string(s.revision) + ",\"asset\":";
  if (s.asset.empty()) {
    out += "null";
  } else {
    const auto [path, base] = asset_in_file(s.asset);
    out += "{\"path\":";
    put_string(out, path);
    out += ",\"base\":\"";
    out += base;
    out += "\"}";
  }
  out += ",\"asset_offset\":";
  put(out, s.asset_offset);
  out += ",\"parts\":[";
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    const ShapePart& part = s.parts[i];
    out += i ? ",\n {\"frame\":" : "\n {\"frame\":";
    put(out, part.frame);
    out += ",\"region\":{\"stamps\":[";
    const auto& stamps = part.region.stamps();
    for (std::size_t k = 0; k < stamps.size(); ++k) {
      out += k ? ",\n  {\"center\":" : "\n  {\"center\":";
      put(out, stamps[k].center);
      out += ",\"radius\":";
      put(out, stamps[k].radius);
      out += stamps[k].erase ? ",\"erase\":true}" : ",\"erase\":false}";
    }
    out += "]},\"view_height\":";
    put(out, part.view_height);
    out += "}";
  }
  out += "]}";
}

void put(std::string& out, const FibreField& f) {
  out += "{\"id\":" + std::to_string(f.id) + ",\"plane\":";
  put(out, f.plane);
  out += ",\"k\":";
  put(out, f.k);
  out += ",\"depth\":";
  put(out, f.depth);
  out += ",\"seed\":" + std::to_string(f.seed);
  out += f.synthesized ? ",\"synthesized\":true" : ",\"synthesized\":false";
  out += ",\"revision\":" + std::to_string(f.revision) + ",\"exemplar\":{\"frame_min\":";
  put(out, f.exemplar.frame_min);
  out += ",\"frame_max\":";
  put(out, f.exemplar.frame_max);
  out += ",\"strokes\":[";
  for (std::size_t i = 0; i < f.exemplar.strokes.size(); ++i) {
    const synth::ExemplarStroke& s = f.exemplar.strokes[i];
    out += i ? ",\n {\"color\":" : "\n {\"color\":";
    put(out, s.color);
    out += ",\"width\":";
    put(out, s.width);
    out += ",\"points\":[";
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      if (k) out += ',';
      put(out, s.points[k]);
    }
    out += "]}";
  }
  out += "]}}";
}

void put(std::string& out, const ContainerFill& f) {
  out += "{\"id\":" + std::to_string(f.id) + ",\"container\":" + std::to_string(f.container) + ",\"elements\":[";
  for (std::size_t i = 0; i < f.elements.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(f.elements[i]);
  }
  out += "],\"seed\":" + std::to_string(f.seed) + ",\"revision\":" + std::to_string(f.revision) + "}";
}

// ---- reading --------------------------------------------------------------------------

std::unique_ptr<ItemReader> element_reader(std::vector<Stroke>& out) { return std::make_unique<StrokeReader>(out); }
std::unique_ptr<ItemReader> element_reader(std::vector<Shape>& out) { return std::make_unique<ShapeReader>(out); }
std::unique_ptr<ItemReader> element_reader(std::vector<FibreField>& out) { return std::make_unique<FibreReader>(out); }
std::unique_ptr<ItemReader> element_reader(std::vector<ContainerFill>& out) {
  return std::make_unique<FillReader>(out);
}

void check_references(const DocumentIds& ids, std::string_view list, const std::vector<ContainerFill>& fills) {
  for (std::size_t i = 0; i < fills.size(); ++i) {
    const ContainerFill& f = fills[i];
    if (!ids.has<Shape>(f.container))
      throw JsonError{{}, item_place(list, i, "container"), "shape " + std::to_string(f.container) + " does not exist"};
    for (std::size_t k = 0; k < f.elements.size(); ++k)
      if (!ids.has<Shape>(f.elements[k]))
        throw JsonError{{}, item_place(list, i, "elements[" + std::to_string(k) + "]"),
                        "shape " + std::to_string(f.elements[k]) + " does not exist"};
  }
}

std::string_view non_utf8_member(const Shape& s) { return is_valid_utf8(s.asset) ? "" : "asset"; }

}  // namespace bs::scene
