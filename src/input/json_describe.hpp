#pragma once
// How our file readers (traces, scenes) name a JSON value in an error message: `string
// "abc"`, `number 2.5`, `true`, `null`, `an object`, `an array of 3`. Strings are cut to
// an excerpt (input/number_text.hpp quoted_excerpt), so a hostile value cannot flood a log.
// Callers link nlohmann_json themselves (it stays out of bs_input's public interface).
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace bs {

std::string describe_json(const nlohmann::json& v);

}  // namespace bs
