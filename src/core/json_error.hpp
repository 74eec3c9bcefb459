#pragma once
// A refusal of a JSON file (core/json_reader.hpp), on its own so that the headers of
// file formats can return it without pulling in the JSON library.
#include <string>

namespace bs {

struct JsonError {
  std::string file;    // the file's name in messages; filled in where the reading began
  std::string place;   // JSON path of the value at fault; empty for the file as a whole
  std::string reason;  // "1.7 is outside [0,1]", "missing", "appears twice", ...

  // "file: place: reason", or "file: reason" when there is no place.
  std::string message() const;
};

}  // namespace bs
