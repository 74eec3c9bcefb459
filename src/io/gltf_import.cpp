#include "io/gltf_import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>
#include <system_error>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

// Three stages, so that no offset or pointer from the file is used before it is checked:
//  1. container: the file is read with a size cap; a GLB's header and chunks are checked
//     here (tinygltf 2.7's own check lets the BIN chunk run 8 bytes past the end);
//  2. gate: the JSON is parsed with nlohmann (after a nesting-depth scan) and reduced to the
//     subset we use, checking the type of every value tinygltf would otherwise truncate
//     (indices) or silently default (negative offsets), refusing every non-embedded URI and
//     dropping images, textures, animations, skins and extensions (tinygltf indexes image
//     buffer views without a range check);
//  3. check: after tinygltf has decoded the reduced document, every cross reference and
//     byte range of its Model is checked against the decoded data sizes; only then is any
//     data read, with memcpy at checked offsets.

namespace bs {

namespace {

using json = nlohmann::json;

constexpr std::uint32_t kGlbMagic = 0x46546C67u;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534Au;
constexpr std::uint32_t kChunkBin = 0x004E4942u;
constexpr std::size_t kMaxNameChars = 256;
constexpr std::int64_t kMaxIndex = std::numeric_limits<int>::max();

class Failure {
 public:
  explicit Failure(std::string file) : m_file(std::move(file)) {}
  std::unexpected<ImportError> operator()(std::string place, std::string reason) const {
    return std::unexpected(ImportError{m_file, std::move(place), std::move(reason)});
  }
  const std::string& file() const { return m_file; }

 private:
  std::string m_file;
};

// Text from the file goes into messages and logs: keep it short and printable.
std::string printable(std::string_view s, std::size_t max = 80) {
  std::string out;
  for (char c : s.substr(0, max)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u == 0x7F) ? '?' : c;
  }
  if (s.size() > max) out += "...";
  return out;
}

std::string at(const std::string& array, std::size_t i) { return array + "[" + std::to_string(i) + "]"; }

std::uint32_t read_u32le(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

// ---------------------------------------------------------------------------------------
// Stage 1: the file and its container.

std::expected<std::vector<unsigned char>, ImportError> read_capped(const std::filesystem::path& path,
                                                                   std::uint64_t cap,
                                                                   const Failure& fail) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec) return fail("file", "cannot open: " + ec.message());
  // Devices and FIFOs could be endless; only plain files are assets.
  if (!std::filesystem::is_regular_file(status)) return fail("file", "not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return fail("file", "cannot read the size: " + ec.message());
  if (size > cap)
    return fail("file", std::to_string(size) + " bytes is over the limit of " + std::to_string(cap));
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("file", "cannot open for reading");
  std::vector<unsigned char> data(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) return fail("file", "short read");
  // A file that grew between the size check and the read is cut at the size we checked.
  return data;
}

struct Container {
  bool glb = false;
  std::string_view json;
  const unsigned char* bin = nullptr;  // GLB BIN chunk payload, if any
  std::size_t bin_size = 0;
};

std::expected<Container, ImportError> open_container(const std::vector<unsigned char>& file,
                                                     const Failure& fail) {
  Container c;
  if (file.size() >= 4 && read_u32le(file.data()) == kGlbMagic) {
    c.glb = true;
    const std::uint64_t size = file.size();
    if (size < 20)
      return fail("GLB header", "the file is " + std::to_string(size) +
                                    " bytes, too short for a GLB header and a JSON chunk");
    const std::uint32_t version = read_u32le(file.data() + 4);
    const std::uint32_t length = read_u32le(file.data() + 8);
    if (version != 2) return fail("GLB header", "version " + std::to_string(version) + ", expected 2");
    if (length != size)
      return fail("GLB header", "declares " + std::to_string(length) + " bytes, but the file has " +
                                    std::to_string(size));
    // Chunks: 8-byte header + payload, each starting and ending on a 4-byte boundary.
    std::uint64_t offset = 12;
    for (int index = 0; offset < length; ++index) {
      const std::string place = "GLB chunk " + std::to_string(index);
      if (length - offset < 8) return fail(place, "chunk header runs past the end of the file");
      const std::uint64_t chunk_len = read_u32le(file.data() + offset);
      const std::uint32_t type = read_u32le(file.data() + offset + 4);
      const std::uint64_t payload = offset + 8;
      if (chunk_len > length - payload)
        return fail(place, "declares " + std::to_string(chunk_len) + " bytes, but only " +
                               std::to_string(length - payload) + " remain in the file");
      if (chunk_len % 4 != 0) return fail(place, "length " + std::to_string(chunk_len) + " is not a multiple of 4");
      if (index == 0) {
        if (type != kChunkJson) return fail(place, "the first chunk must be JSON");
        if (chunk_len == 0) return fail(place, "empty JSON chunk");
        c.json = std::string_view(reinterpret_cast<const char*>(file.data() + payload), chunk_len);
      } else if (index == 1 && type == kChunkBin) {
        c.bin = file.data() + payload;
        c.bin_size = chunk_len;
      } else if (type == kChunkJson || type == kChunkBin) {
        return fail(place, "a JSON or BIN chunk out of place");
      }  // other chunk types are reserved for extensions and must be ignored
      offset = payload + chunk_len;
    }
    if (c.json.empty()) return fail("GLB chunk 0", "missing JSON chunk");
    // The JSON chunk is padded with spaces; some writers pad with NULs.
    while (!c.json.empty() && (c.json.back() == ' ' || c.json.back() == '\0')) c.json.remove_suffix(1);
    return c;
  }
  std::string_view text(reinterpret_cast<const char*>(file.data()), file.size());
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // tolerated UTF-8 BOM
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || text[first] != '{')
    return fail("file", "neither a GLB (magic \"glTF\") nor a JSON glTF document");
  c.json = text;
  return c;
}

// Counts bracket nesting outside strings, so that a hostile document cannot drive any
// recursive consumer (tinygltf's value conversion is recursive) into a stack overflow.
std::size_t json_depth(std::string_view text) {
  std::size_t depth = 0, max_depth = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      max_depth = std::max(max_depth, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return max_depth;
}

// ---------------------------------------------------------------------------------------
// Stage 2: the gate.

struct GateResult {
  json reduced;
  std::vector<bool> accessor_sparse;     // refused where used
  std::optional<double> unit_to_metres;  // asset.extras.biosketch.scene_unit_to_metres
  std::string generator;
  std::vector<std::string> warnings;
};

class Gate {
 public:
  Gate(const json& doc, const Container& c, const ImportLimits& limits, const Failure& fail)
      : m_doc(doc), m_container(c), m_limits(limits), m_fail(fail) {}

  std::expected<GateResult, ImportError> run() {
    if (!m_doc.is_object()) return m_fail("JSON", "the root is not an object");
    if (auto r = asset(); !r) return std::unexpected(r.error());
    if (auto it = m_doc.find("extensionsRequired"); it != m_doc.end()) {
      if (!it->is_array()) return m_fail("extensionsRequired", "not an array");
      if (!it->empty()) {
        const json& first = it->front();
        return m_fail("extensionsRequired",
                      "requires extension " + (first.is_string() ? printable(first.get_ref<const std::string&>()) : std::string("?")) +
                          ", which is not supported");
      }
    }
    for (const char* ignored : {"images", "textures", "samplers", "animations", "skins", "cameras"}) {
      if (auto it = m_doc.find(ignored); it != m_doc.end() && it->is_array() && !it->empty())
        m_out.warnings.push_back(std::string(ignored) + " ignored");
    }
    m_out.reduced["asset"] = m_asset;
    for (auto [key, fn] : {std::pair{"buffers", &Gate::buffer}, std::pair{"bufferViews", &Gate::buffer_view},
                           std::pair{"accessors", &Gate::accessor}, std::pair{"materials", &Gate::material},
                           std::pair{"meshes", &Gate::mesh}, std::pair{"nodes", &Gate::node},
                           std::pair{"scenes", &Gate::scene}}) {
      if (auto r = array(key, fn); !r) return std::unexpected(r.error());
    }
    if (auto it = m_doc.find("scene"); it != m_doc.end()) {
      if (!is_index(*it)) return m_fail("scene", "not a valid index");
      if (it->get<std::uint64_t>() >= count_of("scenes"))
        return m_fail("scene", "refers to scenes[" + std::to_string(it->get<std::uint64_t>()) + "], which does not exist");
      m_out.reduced["scene"] = *it;
    }
    return std::move(m_out);
  }

 private:
  using Member = std::expected<json, ImportError> (Gate::*)(const json&, const std::string&, std::size_t);

  static bool is_index(const json& v) {
    return v.is_number_unsigned() && v.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMaxIndex);
  }
  static bool is_finite_number(const json& v) {
    return v.is_number() && std::isfinite(v.get<double>());
  }

  std::expected<void, ImportError> asset() {
    auto it = m_doc.find("asset");
    if (it == m_doc.end() || !it->is_object()) return m_fail("asset", "missing or not an object");
    auto version = it->find("version");
    if (version == it->end() || !version->is_string()) return m_fail("asset", "no version string");
    const std::string& v = version->get_ref<const std::string&>();
    if (!v.starts_with("2.")) return m_fail("asset", "glTF version " + printable(v) + ", expected 2.x");
    if (auto min = it->find("minVersion"); min != it->end() && !(min->is_string() && *min == "2.0"))
      return m_fail("asset", "minVersion is not 2.0");
    m_asset["version"] = "2.0";
    if (auto g = it->find("generator"); g != it->end() && g->is_string())
      m_out.generator = printable(g->get_ref<const std::string&>(), kMaxNameChars);
    // Our own exports record the scene unit; other files simply have none.
    if (auto ex = it->find("extras"); ex != it->end() && ex->is_object()) {
      if (auto bsx = ex->find("biosketch"); bsx != ex->end() && bsx->is_object()) {
        if (auto u = bsx->find("scene_unit_to_metres"); u != bsx->end() && is_finite_number(*u) && u->get<double>() > 0.0)
          m_out.unit_to_metres = u->get<double>();
      }
    }
    return {};
  }

  std::expected<void, ImportError> array(const char* key, Member fn) {
    auto it = m_doc.find(key);
    if (it == m_doc.end()) return {};
    if (!it->is_array()) return m_fail(key, "not an array");
    json out = json::array();
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string place = at(key, i);
      if (!(*it)[i].is_object()) return m_fail(place, "not an object");
      auto r = (this->*fn)((*it)[i], place, i);
      if (!r) return std::unexpected(r.error());
      out.push_back(std::move(*r));
    }
    m_out.reduced[key] = std::move(out);
    return {};
  }

  // Copies `key` if it is an index; `required` makes its absence an error.
  std::expected<void, ImportError> copy_index(const json& o, json& out, const char* key,
                                              const std::string& place, bool required) {
    auto it = o.find(key);
    if (it == o.end()) {
      if (required) return m_fail(place, std::string("missing ") + key);
      return {};
    }
    if (!is_index(*it)) return m_fail(place, std::string(key) + " is not a valid index");
    out[key] = *it;
    return {};
  }

  std::size_t count_of(const char* array) const {
    auto it = m_doc.find(array);
    return it != m_doc.end() && it->is_array() ? it->size() : 0;
  }

  // An index into the top-level `array`, copied after its range is checked (tinygltf
  // checks some references itself, but without saying where).
  std::expected<void, ImportError> copy_ref(const json& o, json& out, const char* key, const char* array,
                                            const std::string& place, bool required) {
    if (auto r = copy_index(o, out, key, place, required); !r) return r;
    if (!out.contains(key)) return {};
    const std::uint64_t v = out[key].get<std::uint64_t>();
    if (v >= count_of(array))
      return m_fail(place, std::string(key) + " refers to " + array + "[" + std::to_string(v) +
                               "], which does not exist");
    return {};
  }

  std::expected<void, ImportError> check_refs(const json& list, const char* array, const std::string& place,
                                              const char* what) {
    for (const json& v : list) {
      if (!is_index(v)) return m_fail(place, std::string(what) + " holds an entry that is not a valid index");
      if (v.get<std::uint64_t>() >= count_of(array))
        return m_fail(place, std::string(what) + " refers to " + array + "[" + std::to_string(v.get<std::uint64_t>()) +
                                 "], which does not exist");
    }
    return {};
  }

  std::expected<void, ImportError> copy_size(const json& o, json& out, const char* key,
                                             const std::string& place, bool required) {
    auto it = o.find(key);
    if (it == o.end()) {
      if (required) return m_fail(place, std::string("missing ") + key);
      return {};
    }
    if (!it->is_number_unsigned()) return m_fail(place, std::string(key) + " is not a non-negative integer");
    out[key] = *it;
    return {};
  }

  static void copy_name(const json& o, json& out) {
    if (auto it = o.find("name"); it != o.end() && it->is_string()) {
      const std::string& name = it->get_ref<const std::string&>();
      std::size_t len = std::min(name.size(), kMaxNameChars);
      // Cut on a UTF-8 character boundary: half a character would not serialise.
      while (len < name.size() && len > 0 && (static_cast<unsigned char>(name[len]) & 0xC0) == 0x80) --len;
      out["name"] = name.substr(0, len);
    }
  }

  std::expected<void, ImportError> copy_numbers(const json& o, json& out, const char* key,
                                                std::size_t n, const std::string& place) {
    auto it = o.find(key);
    if (it == o.end()) return {};
    if (!it->is_array() || it->size() != n)
      return m_fail(place, std::string(key) + " is not an array of " + std::to_string(n) + " numbers");
    for (const json& v : *it)
      if (!is_finite_number(v)) return m_fail(place, std::string(key) + " has a non-finite or non-numeric entry");
    out[key] = *it;
    return {};
  }

  // Only embedded base64 data; everything else would make the importer open files or
  // sockets named by the asset, which a kiosk must never do.
  std::expected<json, ImportError> buffer(const json& o, const std::string& place, std::size_t i) {
    json out;
    auto len = o.find("byteLength");
    if (len == o.end() || !len->is_number_unsigned() || len->get<std::uint64_t>() == 0)
      return m_fail(place, "byteLength is missing or not a positive integer");
    const std::uint64_t byte_length = len->get<std::uint64_t>();
    out["byteLength"] = byte_length;
    auto uri = o.find("uri");
    if (uri == o.end()) {
      if (!m_container.glb || i != 0) return m_fail(place, "no uri, and only the first buffer of a GLB may use the BIN chunk");
      if (m_container.bin == nullptr) return m_fail(place, "refers to the GLB BIN chunk, but the file has none");
      // The BIN chunk is padded to 4 bytes, so it may be up to 3 bytes longer.
      if (byte_length > m_container.bin_size || m_container.bin_size - byte_length > 3)
        return m_fail(place, "byteLength " + std::to_string(byte_length) + " does not match the BIN chunk of " +
                                 std::to_string(m_container.bin_size) + " bytes");
      return out;
    }
    if (!uri->is_string()) return m_fail(place, "uri is not a string");
    const std::string& u = uri->get_ref<const std::string&>();
    static constexpr std::string_view kPrefixes[] = {"data:application/octet-stream;base64,",
                                                     "data:application/gltf-buffer;base64,"};
    std::string_view payload;
    bool embedded = false;
    for (std::string_view prefix : kPrefixes) {
      if (std::string_view(u).starts_with(prefix)) {
        payload = std::string_view(u).substr(prefix.size());
        embedded = true;
      }
    }
    if (!embedded) {
      std::string why;
      if (u.starts_with("data:")) why = "data URI that is not base64 application/octet-stream or gltf-buffer";
      else if (u.find("://") != std::string::npos) why = "remote URI";
      else if (u.starts_with("/") || u.find("..") != std::string::npos || u.find('\\') != std::string::npos)
        why = "path outside the asset's folder";
      else why = "external file";
      return m_fail(place + ".uri", "refused " + why + " \"" + printable(u) +
                                        "\": only embedded (data: base64 or GLB) buffers are loaded");
    }
    // Strict base64, so that the decoded size is known before anything is decoded.
    if (payload.size() % 4 != 0) return m_fail(place + ".uri", "base64 data length is not a multiple of 4");
    std::size_t pad = 0;
    for (std::size_t k = 0; k < payload.size(); ++k) {
      const char ch = payload[k];
      const bool alnum = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9');
      if (ch == '=') {
        if (k + 2 < payload.size()) return m_fail(place + ".uri", "misplaced base64 padding");
        ++pad;
      } else if (!(alnum || ch == '+' || ch == '/') || pad > 0) {
        return m_fail(place + ".uri", "invalid base64 data");
      }
    }
    const std::uint64_t decoded = payload.size() / 4 * 3 - pad;
    if (decoded != byte_length)
      return m_fail(place, "byteLength " + std::to_string(byte_length) + " but the embedded data holds " +
                               std::to_string(decoded) + " bytes");
    out["uri"] = u;
    return out;
  }

  std::expected<json, ImportError> buffer_view(const json& o, const std::string& place, std::size_t) {
    json out;
    for (auto r : {copy_ref(o, out, "buffer", "buffers", place, true), copy_size(o, out, "byteOffset", place, false),
                   copy_size(o, out, "byteLength", place, true), copy_size(o, out, "byteStride", place, false)})
      if (!r) return std::unexpected(r.error());
    // tinygltf refuses bad strides itself, but without saying where.
    if (out.contains("byteStride")) {
      const std::uint64_t stride = out["byteStride"].get<std::uint64_t>();
      if (stride < 4 || stride > 252 || stride % 4 != 0)
        return m_fail(place, "byteStride " + std::to_string(stride) + " is not a multiple of 4 in [4, 252]");
    }
    return out;
  }

  std::expected<json, ImportError> accessor(const json& o, const std::string& place, std::size_t) {
    json out;
    for (auto r : {copy_ref(o, out, "bufferView", "bufferViews", place, false), copy_size(o, out, "byteOffset", place, false),
                   copy_size(o, out, "count", place, true)})
      if (!r) return std::unexpected(r.error());
    auto ct = o.find("componentType");
    static constexpr std::uint64_t kTypes[] = {5120, 5121, 5122, 5123, 5125, 5126};
    if (ct == o.end() || !ct->is_number_unsigned() ||
        std::find(std::begin(kTypes), std::end(kTypes), ct->get<std::uint64_t>()) == std::end(kTypes))
      return m_fail(place, "componentType " + (ct == o.end() ? std::string("missing") : printable(ct->dump())) +
                               " is not a glTF component type");
    out["componentType"] = *ct;
    auto type = o.find("type");
    static constexpr std::string_view kShapes[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    if (type == o.end() || !type->is_string() ||
        std::find(std::begin(kShapes), std::end(kShapes), type->get_ref<const std::string&>()) == std::end(kShapes))
      return m_fail(place, "type is missing or not a glTF accessor type");
    out["type"] = *type;
    if (auto n = o.find("normalized"); n != o.end()) {
      if (!n->is_boolean()) return m_fail(place, "normalized is not a boolean");
      out["normalized"] = *n;
    }
    const std::uint64_t count = o.at("count").get<std::uint64_t>();
    const std::uint64_t cap = std::max<std::uint64_t>(m_limits.max_vertices, 3ull * m_limits.max_triangles + 2);
    if (count == 0) return m_fail(place, "count is 0");
    if (count > cap)
      return m_fail(place, "count " + std::to_string(count) + " is over the limit of " + std::to_string(cap));
    m_out.accessor_sparse.push_back(o.contains("sparse"));
    return out;
  }

  std::expected<json, ImportError> material(const json& o, const std::string& place, std::size_t) {
    json out;
    copy_name(o, out);
    if (auto pbr = o.find("pbrMetallicRoughness"); pbr != o.end()) {
      if (!pbr->is_object()) return m_fail(place, "pbrMetallicRoughness is not an object");
      json p = json::object();
      if (auto r = copy_numbers(*pbr, p, "baseColorFactor", 4, place + ".pbrMetallicRoughness"); !r)
        return std::unexpected(r.error());
      out["pbrMetallicRoughness"] = std::move(p);
    }
    if (auto a = o.find("alphaMode"); a != o.end()) {
      if (!a->is_string() || !(*a == "OPAQUE" || *a == "MASK" || *a == "BLEND"))
        return m_fail(place, "alphaMode is not OPAQUE, MASK or BLEND");
      out["alphaMode"] = *a;
    }
    if (auto d = o.find("doubleSided"); d != o.end()) {
      if (!d->is_boolean()) return m_fail(place, "doubleSided is not a boolean");
      out["doubleSided"] = *d;
    }
    return out;
  }

  std::expected<json, ImportError> mesh(const json& o, const std::string& place, std::size_t) {
    json out;
    copy_name(o, out);
    auto prims = o.find("primitives");
    if (prims == o.end() || !prims->is_array() || prims->empty())
      return m_fail(place, "primitives is missing, empty or not an array");
    json list = json::array();
    for (std::size_t j = 0; j < prims->size(); ++j) {
      const std::string pplace = place + "." + at("primitives", j);
      const json& p = (*prims)[j];
      if (!p.is_object()) return m_fail(pplace, "not an object");
      json q;
      auto attrs = p.find("attributes");
      if (attrs == p.end() || !attrs->is_object()) return m_fail(pplace, "attributes is missing or not an object");
      json a = json::object();
      for (auto it = attrs->begin(); it != attrs->end(); ++it) {
        if (!is_index(it.value()))
          return m_fail(pplace, "attribute " + printable(it.key()) + " is not a valid accessor index");
        if (it.value().get<std::uint64_t>() >= count_of("accessors"))
          return m_fail(pplace, "attribute " + printable(it.key()) + " refers to accessors[" +
                                    std::to_string(it.value().get<std::uint64_t>()) + "], which does not exist");
        // Only what a TriMesh holds; texture coordinates, colours, joints are not needed.
        if (it.key() == "POSITION" || it.key() == "NORMAL") a[it.key()] = it.value();
      }
      q["attributes"] = std::move(a);
      for (auto r : {copy_ref(p, q, "indices", "accessors", pplace, false), copy_ref(p, q, "material", "materials", pplace, false),
                     copy_index(p, q, "mode", pplace, false)})
        if (!r) return std::unexpected(r.error());
      list.push_back(std::move(q));
    }
    out["primitives"] = std::move(list);
    return out;
  }

  std::expected<json, ImportError> node(const json& o, const std::string& place, std::size_t i) {
    if (i >= m_limits.max_nodes)
      return m_fail(place, "more than " + std::to_string(m_limits.max_nodes) + " nodes");
    json out;
    copy_name(o, out);
    if (auto r = copy_ref(o, out, "mesh", "meshes", place, false); !r) return std::unexpected(r.error());
    if (auto c = o.find("children"); c != o.end()) {
      if (!c->is_array()) return m_fail(place, "children is not an array");
      if (auto r = check_refs(*c, "nodes", place, "children"); !r) return std::unexpected(r.error());
      out["children"] = *c;
    }
    for (auto r : {copy_numbers(o, out, "matrix", 16, place), copy_numbers(o, out, "translation", 3, place),
                   copy_numbers(o, out, "rotation", 4, place), copy_numbers(o, out, "scale", 3, place)})
      if (!r) return std::unexpected(r.error());
    if (out.contains("matrix") && (out.contains("translation") || out.contains("rotation") || out.contains("scale")))
      return m_fail(place, "has both a matrix and translation/rotation/scale");
    return out;
  }

  std::expected<json, ImportError> scene(const json& o, const std::string& place, std::size_t) {
    json out;
    copy_name(o, out);
    if (auto n = o.find("nodes"); n != o.end()) {
      if (!n->is_array()) return m_fail(place, "nodes is not an array");
      if (auto r = check_refs(*n, "nodes", place, "nodes"); !r) return std::unexpected(r.error());
      out["nodes"] = *n;
    }
    return out;
  }

  const json& m_doc;
  const Container& m_container;
  const ImportLimits& m_limits;
  const Failure& m_fail;
  json m_asset;
  GateResult m_out;
};

// ---------------------------------------------------------------------------------------
// tinygltf, with every way to reach outside the given bytes switched off.

bool no_file_exists(const std::string&, void*) { return false; }
std::string no_expand(const std::string& path, void*) { return path; }
bool no_read(std::vector<unsigned char>*, std::string* err, const std::string&, void*) {
  if (err) *err = "external files are disabled";
  return false;
}
bool no_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is disabled";
  return false;
}
bool no_image(tinygltf::Image*, const int, std::string* err, std::string*, int, int, const unsigned char*, int,
              void*) {
  if (err) *err = "images are not loaded";
  return false;
}

std::expected<tinygltf::Model, ImportError> decode(const Container& c, const std::string& reduced_json,
                                                   const Failure& fail) {
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&no_file_exists, &no_expand, &no_read, &no_write, nullptr});
  loader.SetImageLoader(&no_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  if (c.glb) {
    // A fresh GLB around the reduced JSON and the checked BIN chunk.
    const std::size_t json_len = (reduced_json.size() + 3) / 4 * 4;
    const std::uint64_t total = 12 + 8 + json_len + (c.bin ? 8 + c.bin_size : 0);
    if (total > std::numeric_limits<std::uint32_t>::max()) return fail("file", "too large for GLB");
    std::vector<unsigned char> glb;
    glb.reserve(static_cast<std::size_t>(total));
    auto put32 = [&](std::uint32_t v) {
      for (int k = 0; k < 4; ++k) glb.push_back(static_cast<unsigned char>(v >> (8 * k)));
    };
    put32(kGlbMagic);
    put32(2);
    put32(static_cast<std::uint32_t>(total));
    put32(static_cast<std::uint32_t>(json_len));
    put32(kChunkJson);
    glb.insert(glb.end(), reduced_json.begin(), reduced_json.end());
    glb.resize(20 + json_len, ' ');
    if (c.bin) {
      put32(static_cast<std::uint32_t>(c.bin_size));
      put32(kChunkBin);
      glb.insert(glb.end(), c.bin, c.bin + c.bin_size);
    }
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), static_cast<unsigned int>(glb.size()), "");
  } else {
    if (reduced_json.size() > std::numeric_limits<unsigned int>::max()) return fail("file", "too large");
    ok = loader.LoadASCIIFromString(&model, &err, &warn, reduced_json.data(),
                                    static_cast<unsigned int>(reduced_json.size()), "");
  }
  if (!ok) return fail("glTF", "tinygltf refused the document: " + printable(err, 200));
  return model;
}

// ---------------------------------------------------------------------------------------
// Stage 3: the check, then the reading.

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

// A checked accessor: where element k starts is base + k * stride, all inside the buffer.
struct View {
  const unsigned char* base = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
  int component_type = 0;
};

class Reader {
 public:
  Reader(const tinygltf::Model& model, const GateResult& gate, const ImportLimits& limits, const Failure& fail)
      : m_model(model), m_gate(gate), m_limits(limits), m_fail(fail) {}

  std::expected<ImportedAsset, ImportError> run() {
    if (auto r = check_views(); !r) return std::unexpected(r.error());
    if (auto r = check_accessors(); !r) return std::unexpected(r.error());
    if (auto r = check_meshes(); !r) return std::unexpected(r.error());
    auto roots = check_hierarchy();
    if (!roots) return std::unexpected(roots.error());
    m_asset.scene_unit_to_metres = m_gate.unit_to_metres;
    m_asset.generator = m_gate.generator;
    m_asset.warnings = m_gate.warnings;
    for (int root : *roots) {
      if (auto r = walk(root); !r) return std::unexpected(r.error());
    }
    return std::move(m_asset);
  }

 private:
  std::expected<void, ImportError> check_views() {
    for (std::size_t i = 0; i < m_model.bufferViews.size(); ++i) {
      const tinygltf::BufferView& v = m_model.bufferViews[i];
      const std::string place = at("bufferViews", i);
      if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m_model.buffers.size())
        return m_fail(place, "buffer " + std::to_string(v.buffer) + " does not exist");
      const std::size_t size = m_model.buffers[static_cast<std::size_t>(v.buffer)].data.size();
      if (v.byteLength == 0) return m_fail(place, "byteLength is 0");
      if (v.byteOffset > size || v.byteLength > size - v.byteOffset)
        return m_fail(place, "bytes " + std::to_string(v.byteOffset) + " + " + std::to_string(v.byteLength) +
                                 " run past the end of buffers[" + std::to_string(v.buffer) + "] (" +
                                 std::to_string(size) + " bytes)");
      if (v.byteStride != 0 && (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4 != 0))
        return m_fail(place, "byteStride " + std::to_string(v.byteStride) + " is not a multiple of 4 in [4, 252]");
    }
    return {};
  }

  std::expected<void, ImportError> check_accessors() {
    for (std::size_t i = 0; i < m_model.accessors.size(); ++i) {
      const tinygltf::Accessor& a = m_model.accessors[i];
      const std::string place = at("accessors", i);
      const int csize = component_size(a.componentType);
      const int ccount = component_count(a.type);
      if (csize == 0) return m_fail(place, "componentType " + std::to_string(a.componentType) + " is not supported");
      if (ccount == 0) return m_fail(place, "type is not supported");
      if (a.bufferView < 0) continue;  // all zeros; refused where used
      if (static_cast<std::size_t>(a.bufferView) >= m_model.bufferViews.size())
        return m_fail(place, "bufferView " + std::to_string(a.bufferView) + " does not exist");
      const tinygltf::BufferView& v = m_model.bufferViews[static_cast<std::size_t>(a.bufferView)];
      // Matrices of 1- and 2-byte components pad each column to 4 bytes; none are read
      // here, so the unpadded size only has to be a lower bound for this range check.
      const std::uint64_t elem = static_cast<std::uint64_t>(csize) * static_cast<std::uint64_t>(ccount);
      const std::uint64_t stride = v.byteStride != 0 ? v.byteStride : elem;
      if (stride < elem)
        return m_fail(place, "byteStride " + std::to_string(stride) + " of bufferViews[" +
                                 std::to_string(a.bufferView) + "] is smaller than one element (" +
                                 std::to_string(elem) + " bytes)");
      if ((v.byteOffset + a.byteOffset) % static_cast<std::uint64_t>(csize) != 0)
        return m_fail(place, "data is not aligned to its component size");
      // count is capped by the gate (< 2^32) and stride <= 252, so this cannot overflow.
      if (a.byteOffset > v.byteLength || (a.count - 1) * stride + elem > v.byteLength - a.byteOffset)
        return m_fail(place, "byteOffset " + std::to_string(a.byteOffset) + " + " + std::to_string(a.count) +
                                 " elements of stride " + std::to_string(stride) + " run past the end of bufferViews[" +
                                 std::to_string(a.bufferView) + "] (" + std::to_string(v.byteLength) + " bytes)");
    }
    return {};
  }

  std::expected<void, ImportError> check_meshes() {
    for (std::size_t m = 0; m < m_model.meshes.size(); ++m) {
      for (std::size_t p = 0; p < m_model.meshes[m].primitives.size(); ++p) {
        const tinygltf::Primitive& prim = m_model.meshes[m].primitives[p];
        const std::string place = at("meshes", m) + "." + at("primitives", p);
        for (const auto& [name, index] : prim.attributes) {
          if (index < 0 || static_cast<std::size_t>(index) >= m_model.accessors.size())
            return m_fail(place, "attribute " + name + " refers to accessors[" + std::to_string(index) +
                                     "], which does not exist");
        }
        if (prim.indices >= 0 && static_cast<std::size_t>(prim.indices) >= m_model.accessors.size())
          return m_fail(place, "indices refers to accessors[" + std::to_string(prim.indices) + "], which does not exist");
        if (prim.material >= 0 && static_cast<std::size_t>(prim.material) >= m_model.materials.size())
          return m_fail(place, "material " + std::to_string(prim.material) + " does not exist");
        if (prim.mode > TINYGLTF_MODE_TRIANGLE_FAN) return m_fail(place, "mode " + std::to_string(prim.mode) + " is not a glTF mode");
      }
    }
    return {};
  }

  // glTF nodes form a forest: each node has at most one parent and no node is its own
  // ancestor. Checking both up front makes the traversal finite and linear; the depth cap
  // bounds the walk's stack.
  std::expected<std::vector<int>, ImportError> check_hierarchy() {
    const std::size_t n = m_model.nodes.size();
    std::vector<int> parent(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
      const tinygltf::Node& node = m_model.nodes[i];
      const std::string place = at("nodes", i);
      if (node.mesh >= 0 && static_cast<std::size_t>(node.mesh) >= m_model.meshes.size())
        return m_fail(place, "mesh " + std::to_string(node.mesh) + " does not exist");
      for (int c : node.children) {
        if (c < 0 || static_cast<std::size_t>(c) >= n)
          return m_fail(place, "child " + std::to_string(c) + " does not exist");
        if (static_cast<std::size_t>(c) == i) return m_fail(place, "cycle in the node hierarchy: the node is its own child");
        if (parent[static_cast<std::size_t>(c)] >= 0)
          return m_fail(at("nodes", static_cast<std::size_t>(c)),
                        "has more than one parent (nodes[" + std::to_string(parent[static_cast<std::size_t>(c)]) +
                            "] and nodes[" + std::to_string(i) + "])");
        parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
      }
    }
    // With one parent each, following parents from any node either reaches a root or loops.
    std::vector<std::uint8_t> state(n, 0);  // 0 unvisited, 1 on the current path, 2 reaches a root
    std::vector<std::size_t> path;
    for (std::size_t i = 0; i < n; ++i) {
      path.clear();
      std::size_t k = i;
      while (state[k] == 0) {
        state[k] = 1;
        path.push_back(k);
        if (parent[k] < 0) break;
        k = static_cast<std::size_t>(parent[k]);
      }
      // Stopped on a node of the current path that has a parent: we came round to it.
      if (state[k] == 1 && parent[k] >= 0 && k != path.back())
        return m_fail(at("nodes", k), "cycle in the node hierarchy: the node is its own ancestor");
      for (std::size_t q : path) state[q] = 2;
    }

    std::vector<int> roots;
    int scene = m_model.defaultScene;
    if (scene >= 0 && static_cast<std::size_t>(scene) >= m_model.scenes.size())
      return m_fail("scene", "scenes[" + std::to_string(scene) + "] does not exist");
    if (scene < 0 && !m_model.scenes.empty()) scene = 0;
    if (scene >= 0) {
      const std::string place = at("scenes", static_cast<std::size_t>(scene));
      for (int r : m_model.scenes[static_cast<std::size_t>(scene)].nodes) {
        if (r < 0 || static_cast<std::size_t>(r) >= n) return m_fail(place, "node " + std::to_string(r) + " does not exist");
        if (parent[static_cast<std::size_t>(r)] >= 0)
          return m_fail(place, "root nodes[" + std::to_string(r) + "] is also a child of nodes[" +
                                   std::to_string(parent[static_cast<std::size_t>(r)]) + "]");
        if (std::find(roots.begin(), roots.end(), r) != roots.end())
          return m_fail(place, "lists nodes[" + std::to_string(r) + "] twice");
        roots.push_back(r);
      }
    } else {
      for (std::size_t i = 0; i < n; ++i)
        if (parent[i] < 0) roots.push_back(static_cast<int>(i));
    }
    return roots;
  }

  std::expected<glm::dmat4, ImportError> local_matrix(std::size_t i) {
    const tinygltf::Node& node = m_model.nodes[i];
    const std::string place = at("nodes", i);
    if (node.matrix.size() == 16) {
      glm::dmat4 m;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[static_cast<std::size_t>(c * 4 + r)];
      return m;
    }
    if (!node.matrix.empty()) return m_fail(place, "matrix does not have 16 entries");
    glm::dmat4 m(1.0);
    if (!node.translation.empty()) {
      if (node.translation.size() != 3) return m_fail(place, "translation does not have 3 entries");
      m[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
    }
    if (!node.rotation.empty()) {
      if (node.rotation.size() != 4) return m_fail(place, "rotation does not have 4 entries");
      glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      const double len = std::sqrt(glm::dot(q, q));
      if (!(len > 1e-12) || !std::isfinite(len)) return m_fail(place, "rotation is not a valid quaternion");
      m = m * glm::dmat4(glm::mat3_cast(q / len));
    }
    if (!node.scale.empty()) {
      if (node.scale.size() != 3) return m_fail(place, "scale does not have 3 entries");
      m = m * glm::dmat4(glm::dmat3(glm::dvec3(node.scale[0], 0, 0), glm::dvec3(0, node.scale[1], 0),
                                    glm::dvec3(0, 0, node.scale[2])));
    }
    return m;
  }

  static bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(m[c][r])) return false;
    return true;
  }

  std::expected<void, ImportError> walk(int root) {
    struct Item {
      int node;
      glm::dmat4 parent;
      std::size_t depth;
    };
    std::vector<Item> stack{{root, glm::dmat4(1.0), 1}};
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      const auto i = static_cast<std::size_t>(item.node);
      const std::string place = at("nodes", i);
      if (item.depth > m_limits.max_node_depth)
        return m_fail(place, "node hierarchy deeper than " + std::to_string(m_limits.max_node_depth));
      auto local = local_matrix(i);
      if (!local) return std::unexpected(local.error());
      const glm::dmat4 world = item.parent * *local;
      if (!finite(world)) return m_fail(place, "world transform is not finite");
      const tinygltf::Node& node = m_model.nodes[i];
      if (node.mesh >= 0) {
        if (auto r = place_mesh(i, static_cast<std::size_t>(node.mesh), world); !r) return r;
      }
      // Reverse order keeps the output in the file's child order.
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
        stack.push_back({*it, world, item.depth + 1});
    }
    return {};
  }

  std::expected<View, ImportError> view_of(int accessor, const std::string& user) {
    const tinygltf::Accessor& a = m_model.accessors[static_cast<std::size_t>(accessor)];
    const std::string place = at("accessors", static_cast<std::size_t>(accessor));
    if (static_cast<std::size_t>(accessor) < m_gate.accessor_sparse.size() &&
        m_gate.accessor_sparse[static_cast<std::size_t>(accessor)])
      return m_fail(place, "sparse accessors are not supported (used by " + user + ")");
    if (a.bufferView < 0) return m_fail(place, "accessor without a bufferView is not supported (used by " + user + ")");
    const tinygltf::BufferView& v = m_model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const tinygltf::Buffer& b = m_model.buffers[static_cast<std::size_t>(v.buffer)];
    View out;
    out.base = b.data.data() + v.byteOffset + a.byteOffset;
    out.stride = v.byteStride != 0
                     ? v.byteStride
                     : static_cast<std::size_t>(component_size(a.componentType) * component_count(a.type));
    out.count = a.count;
    out.component_type = a.componentType;
    return out;
  }

  std::expected<View, ImportError> float_vec3(int accessor, const std::string& user) {
    const tinygltf::Accessor& a = m_model.accessors[static_cast<std::size_t>(accessor)];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.type != TINYGLTF_TYPE_VEC3 || a.normalized)
      return m_fail(at("accessors", static_cast<std::size_t>(accessor)),
                    user + " must be float VEC3 (quantised attributes are not supported)");
    return view_of(accessor, user);
  }

  static glm::vec3 load_vec3(const View& v, std::size_t k) {
    glm::vec3 out;
    std::memcpy(&out, v.base + k * v.stride, sizeof out);
    return out;
  }

  static std::uint32_t load_index(const View& v, std::size_t k) {
    const unsigned char* p = v.base + k * v.stride;
    switch (v.component_type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t s;
        std::memcpy(&s, p, 2);
        return s;
      }
      default: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
      }
    }
  }

  std::expected<void, ImportError> place_mesh(std::size_t node_index, std::size_t mesh_index, const glm::dmat4& world) {
    const tinygltf::Mesh& mesh = m_model.meshes[mesh_index];
    const tinygltf::Node& node = m_model.nodes[node_index];
    const glm::dmat3 linear(world);
    const double det = glm::determinant(linear);
    // Normals go with the inverse transpose; a singular transform flattens the mesh and
    // leaves no meaningful normal direction.
    const bool normals_ok = std::isfinite(det) && std::abs(det) > 1e-300;
    const glm::dmat3 normal_matrix = normals_ok ? glm::transpose(glm::inverse(linear)) : glm::dmat3(1.0);

    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string place = at("meshes", mesh_index) + "." + at("primitives", p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        m_asset.warnings.push_back(place + ": points/lines primitive skipped");
        continue;
      }
      auto pos_it = prim.attributes.find("POSITION");
      if (pos_it == prim.attributes.end()) {
        m_asset.warnings.push_back(place + ": no POSITION, skipped");
        continue;
      }
      auto pos = float_vec3(pos_it->second, place + " POSITION");
      if (!pos) return std::unexpected(pos.error());
      const std::size_t nv = pos->count;
      if (nv > m_limits.max_vertices - std::min(m_vertices, m_limits.max_vertices))
        return m_fail(place, "placing it at " + at("nodes", node_index) + " exceeds the limit of " +
                                 std::to_string(m_limits.max_vertices) + " vertices in all");

      // Corner list of the primitive, before the strip/fan conversion.
      std::vector<std::uint32_t> corners;
      std::size_t ncorners = nv;
      std::optional<View> idx;
      if (prim.indices >= 0) {
        const tinygltf::Accessor& a = m_model.accessors[static_cast<std::size_t>(prim.indices)];
        const std::string iplace = at("accessors", static_cast<std::size_t>(prim.indices));
        if (a.type != TINYGLTF_TYPE_SCALAR ||
            !(a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
              a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
              a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
          return m_fail(iplace, "indices must be unsigned byte, short or int scalars");
        auto v = view_of(prim.indices, place + " indices");
        if (!v) return std::unexpected(v.error());
        idx = *v;
        ncorners = v->count;
      }
      std::size_t ntris = 0;
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (ncorners % 3 != 0) return m_fail(place, std::to_string(ncorners) + " corners is not a whole number of triangles");
        ntris = ncorners / 3;
      } else {
        if (ncorners < 3) return m_fail(place, "a strip or fan needs at least 3 vertices");
        ntris = ncorners - 2;
      }
      if (ntris > m_limits.max_triangles - std::min(m_triangles, m_limits.max_triangles))
        return m_fail(place, "placing it at " + at("nodes", node_index) + " exceeds the limit of " +
                                 std::to_string(m_limits.max_triangles) + " triangles in all");
      corners.resize(ncorners);
      for (std::size_t k = 0; k < ncorners; ++k) {
        const std::uint32_t c = idx ? load_index(*idx, k) : static_cast<std::uint32_t>(k);
        if (c >= nv)
          return m_fail(at("accessors", static_cast<std::size_t>(prim.indices)),
                        "index " + std::to_string(k) + " is " + std::to_string(c) + ", past the " +
                            std::to_string(nv) + " vertices of " + place);
        corners[k] = c;
      }

      ImportedMesh out;
      out.name = node.name + "/" + mesh.name;
      TriMesh& tm = out.mesh;
      tm.positions.resize(nv);
      for (std::size_t k = 0; k < nv; ++k) {
        const glm::vec3 raw = load_vec3(*pos, k);
        if (!std::isfinite(raw.x) || !std::isfinite(raw.y) || !std::isfinite(raw.z))
          return m_fail(at("accessors", static_cast<std::size_t>(pos_it->second)),
                        "vertex " + std::to_string(k) + " has a non-finite position");
        const glm::dvec4 w = world * glm::dvec4(glm::dvec3(raw), 1.0);
        const glm::vec3 f(w);
        if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z))
          return m_fail(at("nodes", node_index), "vertex " + std::to_string(k) + " of " + place +
                                                      " overflows once transformed");
        tm.positions[k] = f;
      }

      if (auto n_it = prim.attributes.find("NORMAL"); n_it != prim.attributes.end()) {
        auto nrm = float_vec3(n_it->second, place + " NORMAL");
        if (!nrm) return std::unexpected(nrm.error());
        if (nrm->count != nv)
          return m_fail(place, "NORMAL has " + std::to_string(nrm->count) + " entries for " + std::to_string(nv) + " positions");
        if (normals_ok) {
          tm.normals.resize(nv);
          for (std::size_t k = 0; k < nv && normals_ok; ++k) {
            const glm::vec3 raw = load_vec3(*nrm, k);
            const glm::dvec3 t = normal_matrix * glm::dvec3(raw);
            const double len = glm::length(t);
            if (!std::isfinite(len) || len <= 0.0) {
              // One unusable normal: drop them all rather than hand out a mix.
              tm.normals.clear();
              m_asset.warnings.push_back(place + ": unusable normal at vertex " + std::to_string(k) + ", normals dropped");
              break;
            }
            tm.normals[k] = glm::vec3(t / len);
          }
        } else {
          m_asset.warnings.push_back(at("nodes", node_index) + ": singular transform, normals dropped");
        }
      }

      const bool mirrored = det < 0.0;
      tm.indices.reserve(ntris * 3);
      auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (mirrored) std::swap(b, c);
        tm.indices.insert(tm.indices.end(), {a, b, c});
      };
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (std::size_t t = 0; t < ntris; ++t) emit(corners[3 * t], corners[3 * t + 1], corners[3 * t + 2]);
      } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // glTF 2.0 3.7.2.1: triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}); repeated
        // vertices are the joins between strips and draw nothing.
        for (std::size_t t = 0; t < ntris; ++t) {
          const std::uint32_t a = corners[t];
          const std::uint32_t b = corners[t + 1 + t % 2];
          const std::uint32_t c = corners[t + 2 - t % 2];
          if (a != b && b != c && a != c) emit(a, b, c);
        }
      } else {
        for (std::size_t t = 0; t < ntris; ++t) emit(corners[t + 1], corners[t + 2], corners[0]);
      }

      if (prim.material >= 0) {
        const tinygltf::Material& mat = m_model.materials[static_cast<std::size_t>(prim.material)];
        const auto& f = mat.pbrMetallicRoughness.baseColorFactor;
        if (f.size() == 4)
          out.base_color = glm::clamp(glm::vec4(static_cast<float>(f[0]), static_cast<float>(f[1]),
                                                static_cast<float>(f[2]), static_cast<float>(f[3])),
                                      glm::vec4(0.0f), glm::vec4(1.0f));
        out.blend = mat.alphaMode == "BLEND";
        out.double_sided = mat.doubleSided;
      }
      m_vertices += nv;
      m_triangles += tm.indices.size() / 3;
      m_asset.meshes.push_back(std::move(out));
    }
    return {};
  }

  const tinygltf::Model& m_model;
  const GateResult& m_gate;
  const ImportLimits& m_limits;
  const Failure& m_fail;
  ImportedAsset m_asset;
  std::size_t m_vertices = 0;
  std::size_t m_triangles = 0;
};

}  // namespace

std::expected<ImportedAsset, ImportError> import_gltf(const std::filesystem::path& path, const ImportLimits& limits) {
  const Failure fail(path.string());
  // tinygltf takes 32-bit lengths; GLB is capped at 4 GiB by its header anyway.
  const std::uint64_t cap = std::min<std::uint64_t>(limits.max_file_bytes, std::numeric_limits<std::uint32_t>::max());
  auto file = read_capped(path, cap, fail);
  if (!file) return std::unexpected(file.error());
  auto container = open_container(*file, fail);
  if (!container) return std::unexpected(container.error());
  if (const std::size_t depth = json_depth(container->json); depth > limits.max_json_depth)
    return fail("JSON", "nested " + std::to_string(depth) + " levels deep, over the limit of " +
                            std::to_string(limits.max_json_depth));
  json doc;
  try {
    doc = json::parse(container->json.begin(), container->json.end());
  } catch (const json::exception& e) {
    return fail("JSON", std::string("not valid JSON: ") + printable(e.what(), 200));
  }
  auto gate = Gate(doc, *container, limits, fail).run();
  if (!gate) return std::unexpected(gate.error());
  std::string reduced;
  try {
    reduced = gate->reduced.dump();
  } catch (const json::exception& e) {
    return fail("JSON", std::string("cannot re-serialise: ") + printable(e.what(), 200));
  }
  auto model = decode(*container, reduced, fail);
  if (!model) return std::unexpected(model.error());
  // The decoded buffers must be exactly what the gate measured.
  for (std::size_t i = 0; i < model->buffers.size(); ++i) {
    if (model->buffers[i].data.size() != gate->reduced.at("buffers").at(i).at("byteLength").get<std::uint64_t>())
      return fail(at("buffers", i), "decoded size differs from byteLength");
  }
  file->clear();
  file->shrink_to_fit();
  return Reader(*model, *gate, limits, fail).run();
}

}  // namespace bs
