#pragma once
// The scene file's value forms (inside io; docs/scene-format.md "Units and conventions"):
// numbers in their shortest exact spelling, vectors, strings, planes, colours, ids,
// element references and rotations, written by put(...) and read through
// core/json_reader.hpp's cursor, which refuses them at their place.
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/json_reader.hpp"
#include "model/shape.hpp"
#include "model/story.hpp"

namespace bs::scene {

// Shortest exact spelling; -0 is written "-0.0" (a JSON reader takes "-0" for the integer
// 0). A non-finite value (never in a valid document) is written as null, which the loader
// (and so save's own check) refuses by its place.
void put(std::string& out, float v);
void put(std::string& out, double v);
void put(std::string& out, glm::vec2 v);
void put(std::string& out, glm::vec3 v);
void put(std::string& out, glm::vec4 v);
void put(std::string& out, const glm::quat& q);  // [w, x, y, z]
void put(std::string& out, const PlaneFrame& p);
void put(std::string& out, const ElementRef& e);  // {"shape", "fill", "clone"}
void put_string(std::string& out, std::string_view s);
// `,"name":value` for an unsigned integer member.
void put_uint(std::string& out, std::string_view name, std::uint64_t v);

glm::vec4 color_at(const JsonCursor& v);  // [r,g,b,a], each in [0,1]
std::uint32_t id_at(const JsonCursor& v);  // 1 .. 2^32-1
std::uint32_t id_or_zero_at(const JsonCursor& v);  // 0 .. 2^32-1 (0: none)
PlaneFrame plane_at(const JsonCursor& v);  // orthonormal axes, within kScenePlaneAxisTolerance
ElementRef element_ref_at(const JsonCursor& v);
glm::quat rotation_at(const JsonCursor& v);  // unit length within kSceneRotationTolerance

// "list[i]", or "list[i].member": the place of an element for whole-document messages.
std::string item_place(std::string_view list, std::size_t i, std::string_view member = {});

}  // namespace bs::scene
