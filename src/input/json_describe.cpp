#include "input/json_describe.hpp"

#include <cstdint>

#include <nlohmann/json.hpp>

#include "input/number_text.hpp"

namespace bs {

std::string describe_json(const nlohmann::json& v) {
  using T = nlohmann::json::value_t;
  switch (v.type()) {
    case T::string: return "string " + quoted_excerpt(v.get_ref<const std::string&>());
    case T::boolean: return v.get<bool>() ? "true" : "false";
    case T::null: return "null";
    case T::object: return "an object";
    case T::array: return "an array of " + std::to_string(v.size());
    case T::number_float: return "number " + format_double(v.get<double>());
    case T::number_integer: return "number " + std::to_string(v.get<std::int64_t>());
    case T::number_unsigned: return "number " + std::to_string(v.get<std::uint64_t>());
    default: return v.type_name();
  }
}

}  // namespace bs
