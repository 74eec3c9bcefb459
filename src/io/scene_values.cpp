#include "io/scene_values.hpp"

#include <cmath>
#include <utility>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/number_text.hpp"
#include "io/scene_file.hpp"

namespace bs::scene {

namespace {

template <int N>
void put_vec(std::string& out, const glm::vec<N, float, glm::defaultp>& v) {
  out += '[';
  for (int i = 0; i < N; ++i) {
    if (i) out += ',';
    put(out, v[i]);
  }
  out += ']';
}

}  // namespace

void put(std::string& out, float v) {
  if (!std::isfinite(v)) out += "null";
  else if (v == 0.0f && std::signbit(v)) out += "-0.0";
  else out += format_float(v);
}

void put(std::string& out, double v) {
  if (!std::isfinite(v)) out += "null";
  else if (v == 0.0 && std::signbit(v)) out += "-0.0";
  else out += format_double(v);
}

void put(std::string& out, glm::vec2 v) { put_vec(out, v); }
void put(std::string& out, glm::vec3 v) { put_vec(out, v); }
void put(std::string& out, glm::vec4 v) { put_vec(out, v); }
void put(std::string& out, const glm::quat& q) { put_vec(out, glm::vec4(q.w, q.x, q.y, q.z)); }

void put(std::string& out, const PlaneFrame& p) {
  out += "{\"origin\":";
  put(out, p.origin);
  out += ",\"x_axis\":";
  put(out, p.x_axis);
  out += ",\"y_axis\":";
  put(out, p.y_axis);
  out += '}';
}

void put(std::string& out, const ElementRef& e) {
  out += "{\"shape\":" + std::to_string(e.shape) + ",\"fill\":" + std::to_string(e.fill) +
         ",\"clone\":" + std::to_string(e.clone) + "}";
}

void put_string(std::string& out, std::string_view s) {
  // Replacement keeps serialising total; save_document refuses strings that are not UTF-8 first.
  out += nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void put_uint(std::string& out, std::string_view name, std::uint64_t v) {
  out += ",\"";
  out += name;
  out += "\":";
  out += std::to_string(v);
}

glm::vec4 color_at(const JsonCursor& v) {
  const glm::vec4 c = v.vec4();
  for (std::size_t i = 0; i < 4; ++i)
    if (!(c[int(i)] >= 0.0f && c[int(i)] <= 1.0f)) v.at(i).fail(format_float(c[int(i)]) + " is outside [0,1]");
  return c;
}

std::uint32_t id_at(const JsonCursor& v) {
  const auto id = std::uint32_t(v.unsigned_integer(0xffffffffu));
  if (id == 0) v.fail("0 is not an id (ids start at 1)");
  return id;
}

std::uint32_t id_or_zero_at(const JsonCursor& v) { return std::uint32_t(v.unsigned_integer(0xffffffffu)); }

PlaneFrame plane_at(const JsonCursor& v) {
  v.object();
  PlaneFrame p;
  p.origin = v.at("origin").vec3();
  p.x_axis = v.at("x_axis").vec3();
  p.y_axis = v.at("y_axis").vec3();
  const float tol = kScenePlaneAxisTolerance;
  for (const auto& [name, axis] : {std::pair{"x_axis", p.x_axis}, std::pair{"y_axis", p.y_axis}}) {
    const double len = glm::length(glm::dvec3(axis));
    if (!(std::abs(len - 1.0) <= tol))
      v.fail_at(name, "length " + format_float(float(len)) + " is not 1 (within " + format_float(tol) + ")");
  }
  const double dot = glm::dot(glm::dvec3(p.x_axis), glm::dvec3(p.y_axis));
  if (!(std::abs(dot) <= tol))
    v.fail("x_axis and y_axis are not perpendicular (dot product " + format_float(float(dot)) + ", allowed within " +
           format_float(tol) + ")");
  return p;
}

ElementRef element_ref_at(const JsonCursor& v) {
  v.object();
  ElementRef e;
  e.shape = id_at(v.at("shape"));
  e.fill = id_or_zero_at(v.at("fill"));
  const JsonCursor clone = v.at("clone");
  e.clone = std::uint32_t(clone.unsigned_integer(0xffffffffu));
  if (e.fill == 0 && e.clone != 0)
    clone.fail(std::to_string(e.clone) + " without a fill (a shape itself is clone 0 of fill 0)");
  return e;
}

glm::quat rotation_at(const JsonCursor& v) {
  const glm::vec4 wxyz = v.vec4();
  const double len = glm::length(glm::dvec4(wxyz));
  const float tol = kSceneRotationTolerance;
  // Refused rather than normalised: normalising would change the bits the file holds.
  if (!(std::abs(len - 1.0) <= tol))
    v.fail("length " + format_float(float(len)) + " is not 1 (within " + format_float(tol) +
           "): not a rotation quaternion [w,x,y,z]");
  return glm::quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

std::string item_place(std::string_view list, std::size_t i, std::string_view member) {
  std::string p = std::string(list) + "[" + std::to_string(i) + "]";
  if (!member.empty()) p = join_json_place(p, member);
  return p;
}

}  // namespace bs::scene
