#include "assets/gltf_asset.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

// Debian's tinygltf is a shared library: the implementation lives in libtinygltf.so, so
// TINYGLTF_IMPLEMENTATION must not be defined here.
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>
#include <stb/stb_image.h>  // the decoder tinygltf uses, for reading an image's header alone

namespace tarn::assets {

namespace {

// Thrown inside the loader and turned into an Error at its edge: validation is deep and
// the checks read better as statements than as a Result threaded through every helper.
struct LoadFailure {
  std::string reason;
};

[[noreturn]] void fail(std::string reason) {
  throw LoadFailure{std::move(reason)};
}

std::string at(const char* array, size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

// tinygltf's messages may span several lines and echo the file's text (a whole data: URI
// among it); an Error is one short line with no control characters.
std::string one_line(std::string text) {
  constexpr size_t kMaxChars = 300;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  std::string out;
  for (char c : text) {
    if (out.size() >= kMaxChars) return out + "...";
    if (c == '\n') {
      out += "; ";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      out += '?';
    } else {
      out += c;
    }
  }
  return out;
}

uint32_t read_u32_le(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr size_t kGlbHeaderBytes = 12;
constexpr size_t kChunkHeaderBytes = 8;

bool is_glb(std::span<const uint8_t> bytes) {
  return bytes.size() >= 4 && read_u32_le(bytes.data()) == kGlbMagic;
}

// The GLB container, checked before tinygltf sees it: tinygltf trusts chunk lengths that
// run past the end, and accepts a zero-sized BIN chunk whose accessors point into nothing.
void check_glb_container(std::span<const uint8_t> bytes) {
  const size_t size = bytes.size();
  if (size < kGlbHeaderBytes) {
    fail("truncated GLB: " + std::to_string(size) + " bytes, the header alone is 12");
  }
  const uint32_t version = read_u32_le(bytes.data() + 4);
  if (version != 2) fail("GLB version " + std::to_string(version) + ", only 2 is supported");
  const uint32_t length = read_u32_le(bytes.data() + 8);
  if (length > size) {
    fail("truncated GLB: header says " + std::to_string(length) + " bytes, file has " +
         std::to_string(size));
  }
  if (length < size) {
    fail("GLB header says " + std::to_string(length) + " bytes, file has " + std::to_string(size));
  }
  size_t offset = kGlbHeaderBytes;
  bool first = true;
  while (offset < length) {
    if (length - offset < kChunkHeaderBytes) {
      fail("truncated GLB: chunk header at byte " + std::to_string(offset) + " is cut off");
    }
    const uint32_t chunk_length = read_u32_le(bytes.data() + offset);
    const uint32_t chunk_type = read_u32_le(bytes.data() + offset + 4);
    const std::string name = first                     ? "JSON chunk"
                             : chunk_type == kChunkBin ? "BIN chunk"
                                                       : "chunk at byte " + std::to_string(offset);
    if (first && chunk_type != kChunkJson) fail("GLB: the first chunk is not JSON");
    if (chunk_length == 0) fail("GLB: zero-sized " + name);
    if (chunk_length > length - offset - kChunkHeaderBytes) {
      fail("truncated GLB: " + name + " of " + std::to_string(chunk_length) +
           " bytes runs past the end of the file");
    }
    offset += kChunkHeaderBytes + chunk_length;
    first = false;
  }
  if (first) fail("truncated GLB: no JSON chunk");
}

// ---------------------------------------------------------------------------------------
// Reading files: regular files only, inside a folder, never through a symbolic link

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// Why a file that exists cannot be read as one.
std::string not_a_file(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a file";
  if (S_ISLNK(mode)) return "is a symbolic link (not followed)";
  if (S_ISSOCK(mode)) return "is a socket, not a file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a file";
  return "is not a regular file";
}

// Text from the file, quoted for an error line: control characters (a newline, an ANSI
// escape) and the quote itself are written as escapes, so the error stays one inert line.
std::string in_quotes(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F || c == '"' || c == '\\') {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02X", u);
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string size_text(size_t bytes) {
  return bytes % (size_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                        : std::to_string(bytes) + " bytes";
}

// A relative path split into its names, or why it may lead somewhere else: absolute, "..",
// a NUL or backslash, or (for a URI) a scheme. "." and empty names are dropped.
std::optional<std::string> split_relative(const std::string& path, bool is_uri,
                                          std::vector<std::string>& names) {
  names.clear();
  if (path.find('\0') != std::string::npos) return "contains a NUL character";
  if (path.find('\\') != std::string::npos) return "contains a backslash";
  if (!path.empty() && path[0] == '/') return "is an absolute path";
  if (is_uri) {
    // RFC 3986: a scheme is a letter, then letters, digits, '+', '-' or '.', then ':'.
    const size_t colon = path.find(':');
    const size_t slash = path.find('/');
    if (colon != std::string::npos && colon > 0 && (slash == std::string::npos || colon < slash) &&
        std::isalpha(static_cast<unsigned char>(path[0])) &&
        std::all_of(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(colon), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
        })) {
      return "has a URI scheme; only relative paths and base64 data: URIs are read";
    }
  }
  size_t start = 0;
  while (start <= path.size()) {
    const size_t end = std::min(path.find('/', start), path.size());
    const std::string name = path.substr(start, end - start);
    if (name == "..") return "contains \"..\", which leads outside the asset's folder";
    if (!name.empty() && name != ".") names.push_back(name);
    start = end + 1;
  }
  if (names.empty()) return "names no file";
  return std::nullopt;
}

// Reads folder/names[0]/.../names[n-1] into `out` when every name below `folder` is a real
// folder or, the last, a regular file of at most `max_bytes`: each step is opened relative
// to the one before with O_NOFOLLOW, so no symbolic link is followed and nothing changes
// between the check and the read; a FIFO or device is never opened (it could block).
// Returns why not, naming the step that failed when it is not the last.
std::optional<std::string> read_below(const std::filesystem::path& folder,
                                      const std::vector<std::string>& names, size_t max_bytes,
                                      const std::string& too_large, std::vector<uint8_t>& out) {
  auto dir = std::make_unique<FileDescriptor>(
      ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir->get() < 0) {
    return "its folder " + in_quotes(folder.string()) +
           " cannot be opened: " + std::strerror(errno);
  }
  for (size_t k = 0; k < names.size(); ++k) {
    const bool last = k + 1 == names.size();
    const std::string& name = names[k];
    struct stat st {};
    if (::fstatat(dir->get(), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
      const std::string why = errno == ENOENT ? "does not exist" : std::strerror(errno);
      return last ? (errno == ENOENT ? std::string("no such file") : why)
                  : in_quotes(name) + " " + why;
    }
    if (!last) {
      if (!S_ISDIR(st.st_mode)) {
        return in_quotes(name) +
               (S_ISLNK(st.st_mode) ? " is a symbolic link (not followed)" : " is not a folder");
      }
      auto next = std::make_unique<FileDescriptor>(
          ::openat(dir->get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
      if (next->get() < 0) return in_quotes(name) + " cannot be opened: " + std::strerror(errno);
      dir = std::move(next);
      continue;
    }
    if (!S_ISREG(st.st_mode)) return not_a_file(st.st_mode);
    // O_NONBLOCK: should the name be swapped for a FIFO after the check, open does not wait.
    const FileDescriptor file(::openat(dir->get(), name.c_str(),
                                       O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
    if (file.get() < 0) return std::string("cannot be opened: ") + std::strerror(errno);
    if (::fstat(file.get(), &st) != 0 || !S_ISREG(st.st_mode)) return not_a_file(st.st_mode);
    const auto size = static_cast<size_t>(st.st_size);
    if (size > max_bytes) return too_large;
    out.resize(size);
    size_t got = 0;
    while (got < size) {
      const ssize_t n = ::read(file.get(), out.data() + got, size - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return std::string("read failed: ") + std::strerror(errno);
      if (n == 0) break;  // shrank while being read
      got += static_cast<size_t>(n);
    }
    out.resize(got);
  }
  return std::nullopt;
}

// tinygltf's URI decoding (percent escapes, and '+' as a space), refusing a malformed
// escape instead of reading past it: the checks below must see the path tinygltf will ask for.
std::optional<std::string> percent_decoded(const std::string& uri) {
  const auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%') {
      if (i + 2 >= uri.size()) return std::nullopt;
      const int high = hex(uri[i + 1]);
      const int low = hex(uri[i + 2]);
      if (high < 0 || low < 0) return std::nullopt;
      out += static_cast<char>(high * 16 + low);
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// The JSON: nesting bounded before tinygltf parses it, then the glTF 2.0 spec's ranges checked
// on the raw values, where tinygltf would drop or reinterpret them (a negative byteStride
// reads as "not given", a negative byteOffset as 0, any componentType up to 5130 passes).

using nlohmann::json;

// Counts the nesting of arrays and objects as nlohmann's SAX parser (iterative) reads the
// text, and stops it at the limit.
class NestingLimit : public json::json_sax_t {
 public:
  explicit NestingLimit(int max_depth) : max_depth_(max_depth) {}

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool key(string_t&) override { return true; }
  bool start_object(std::size_t) override { return ++depth_ <= max_depth_; }
  bool start_array(std::size_t) override { return ++depth_ <= max_depth_; }
  bool end_object() override { return --depth_ >= 0; }
  bool end_array() override { return --depth_ >= 0; }
  bool parse_error(std::size_t, const std::string&,
                   const nlohmann::detail::exception& error) override {
    error_ = error.what();
    return false;
  }

  bool too_deep() const { return depth_ > max_depth_; }
  const std::string& error() const { return error_; }

 private:
  int max_depth_;
  int depth_ = 0;
  std::string error_;
};

// Parses the text, refusing more than `max_depth` levels of arrays and objects before any is
// built: tinygltf's own conversion recurses once per level (20,000 levels overflowed the
// stack), and so do nlohmann's DOM's destructor and dump.
json parse_bounded_json(std::span<const uint8_t> text, int max_depth) {
  NestingLimit limit(max_depth);
  if (!json::sax_parse(text.begin(), text.end(), &limit)) {
    if (limit.too_deep()) {
      fail("JSON nests deeper than " + std::to_string(max_depth) + " arrays and objects");
    }
    fail("JSON: " + limit.error());
  }
  return json::parse(text.begin(), text.end());
}

const char* component_type_name(int64_t type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return nullptr;  // not in glTF 2.0 (tinygltf also knows INT and DOUBLE)
  }
}

int component_bytes(int64_t type) {
  return type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1
         : type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
             ? 2
             : 4;
}

// The accessor types and their component counts.
constexpr std::pair<const char*, int> kAccessorTypes[] = {
    {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 4}, {"MAT3", 9}, {"MAT4", 16}};

int accessor_components(const std::string& type) {
  for (const auto& [name, components] : kAccessorTypes) {
    if (type == name) return components;
  }
  return 0;
}

std::string format_double(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

// Typed access to one JSON object, every refusal naming the field ("where.key").
class Fields {
 public:
  Fields(const json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object_.is_object()) fail(where_ + ": must be an object");
  }

  const std::string& where() const { return where_; }
  std::string field(const char* key) const { return where_.empty() ? key : where_ + "." + key; }
  bool has(const char* key) const { return object_.contains(key); }
  const json* get(const char* key) const {
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }

  // An integer in [min, max]; nullopt when absent and not required.
  std::optional<int64_t> integer(const char* key, int64_t min, int64_t max,
                                 bool required = false) const {
    const json* value = get(key);
    if (value == nullptr) {
      if (required) fail(field(key) + ": is missing");
      return std::nullopt;
    }
    if (!value->is_number_integer()) fail(field(key) + ": must be an integer");
    if (value->is_number_unsigned() &&
        value->get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      fail(field(key) + ": " + value->dump() + " is too large");
    }
    const auto x = value->get<int64_t>();
    if (x < min || x > max) {
      fail(field(key) + ": " + std::to_string(x) +
           (max == kNoMax ? " is below " + std::to_string(min)
                          : " is outside " + std::to_string(min) + ".." + std::to_string(max)));
    }
    return x;
  }

  // An index into the document's array `target` of `target_size` entries.
  std::optional<int64_t> index(const char* key, const char* target, size_t target_size,
                               bool required = false) const {
    const std::optional<int64_t> i = integer(key, 0, kNoMax, required);
    if (i && static_cast<uint64_t>(*i) >= target_size) {
      fail(field(key) + ": " + at(target, static_cast<size_t>(*i)) +
           " does not exist (the file has " + std::to_string(target_size) + ")");
    }
    return i;
  }

  std::optional<std::string> string(const char* key, bool required = false) const {
    const json* value = get(key);
    if (value == nullptr) {
      if (required) fail(field(key) + ": is missing");
      return std::nullopt;
    }
    if (!value->is_string()) fail(field(key) + ": must be a string");
    return value->get<std::string>();
  }

  bool boolean(const char* key) const {
    const json* value = get(key);
    if (value == nullptr) return false;
    if (!value->is_boolean()) fail(field(key) + ": must be true or false");
    return value->get<bool>();
  }

  // An array of `count` numbers in [min, max]; empty when absent.
  std::vector<double> numbers(const char* key, size_t count, double min, double max,
                              const std::string& what = "") const {
    const json* value = get(key);
    if (value == nullptr) return {};
    const std::string needs = ": needs " + std::to_string(count) + " numbers" + what;
    if (!value->is_array() || value->size() != count) fail(field(key) + needs);
    std::vector<double> out;
    for (const json& x : *value) {
      if (!x.is_number()) fail(field(key) + needs);
      const double d = x.get<double>();
      if (d < min || d > max) {
        fail(field(key) + ": " + format_double(d) + " is outside " + format_double(min) + ".." +
             format_double(max));
      }
      out.push_back(d);
    }
    return out;
  }

  // An array of distinct indices into `target`.
  std::vector<size_t> indices(const char* key, const char* target, size_t target_size) const {
    const json* value = get(key);
    if (value == nullptr) return {};
    if (!value->is_array()) fail(field(key) + ": must be an array");
    std::vector<size_t> out;
    for (const json& x : *value) {
      if (!x.is_number_integer() || x.get<int64_t>() < 0) {
        fail(field(key) + ": " + x.dump() + " is not an index");
      }
      const auto i = x.get<uint64_t>();
      if (i >= target_size) {
        fail(field(key) + ": " + at(target, i) + " does not exist (the file has " +
             std::to_string(target_size) + ")");
      }
      out.push_back(i);
    }
    std::vector<size_t> sorted = out;
    std::sort(sorted.begin(), sorted.end());
    const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if (twice != sorted.end()) fail(field(key) + ": " + at(target, *twice) + " is listed twice");
    return out;
  }

  static constexpr int64_t kNoMax = std::numeric_limits<int64_t>::max();

 private:
  const json& object_;
  std::string where_;
};

const json& top_array(const json& doc, const char* name) {
  static const json kNone = json::array();  // an immutable constant, not shared state
  const auto it = doc.find(name);
  if (it == doc.end()) return kNone;
  if (!it->is_array()) fail(std::string(name) + ": must be an array");
  return *it;
}

// What each attribute semantic may hold (spec 3.7.2.1), for the semantics the spec defines.
struct AttributeRule {
  const char* prefix;  // the semantic, or its prefix before "_n"
  bool indexed;        // TEXCOORD_0, TEXCOORD_1, ...
  std::vector<int> components;
  bool floats;           // FLOAT allowed
  bool normalized_ints;  // normalised UNSIGNED_BYTE / UNSIGNED_SHORT allowed
  bool plain_ints;       // UNSIGNED_BYTE / UNSIGNED_SHORT allowed (JOINTS)
  const char* allowed;   // in words, for the error
};

const std::vector<AttributeRule>& attribute_rules() {
  static const std::vector<AttributeRule> kRules = {
      {"POSITION", false, {3}, true, false, false, "FLOAT VEC3"},
      {"NORMAL", false, {3}, true, false, false, "FLOAT VEC3"},
      {"TANGENT", false, {4}, true, false, false, "FLOAT VEC4"},
      {"TEXCOORD",
       true,
       {2},
       true,
       true,
       false,
       "FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT, VEC2"},
      {"COLOR",
       true,
       {3, 4},
       true,
       true,
       false,
       "FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT, VEC3 or VEC4"},
      {"JOINTS", true, {4}, false, false, true, "UNSIGNED_BYTE or UNSIGNED_SHORT VEC4"},
      {"WEIGHTS",
       true,
       {4},
       true,
       true,
       false,
       "FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT, VEC4"},
  };
  return kRules;
}

const AttributeRule* attribute_rule(const std::string& semantic) {
  for (const AttributeRule& rule : attribute_rules()) {
    const std::string prefix = rule.prefix;
    if (!rule.indexed && semantic == prefix) return &rule;
    if (rule.indexed && semantic.size() > prefix.size() + 1 &&
        semantic.rfind(prefix + "_", 0) == 0 &&
        std::all_of(semantic.begin() + static_cast<std::ptrdiff_t>(prefix.size()) + 1,
                    semantic.end(),
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
      return &rule;
    }
  }
  return nullptr;
}

// The spec's ranges for every field the loader uses, checked from the top of the document
// down (so a broken reference is named where it is made). Buffer and image URIs are checked
// to stay inside the asset's folder; `uri_fields` maps each decoded URI to its field, for
// the errors of the file checks that follow when tinygltf reads them.
void check_spec(const json& doc, std::map<std::string, std::string>& uri_fields) {
  if (!doc.is_object()) fail("the JSON is not an object");
  const json& scenes = top_array(doc, "scenes");
  const json& nodes = top_array(doc, "nodes");
  const json& meshes = top_array(doc, "meshes");
  const json& materials = top_array(doc, "materials");
  const json& textures = top_array(doc, "textures");
  const json& images = top_array(doc, "images");
  const json& samplers = top_array(doc, "samplers");
  const json& accessors = top_array(doc, "accessors");
  const json& buffer_views = top_array(doc, "bufferViews");
  const json& buffers = top_array(doc, "buffers");

  Fields(doc, "").index("scene", "scenes", scenes.size());
  for (size_t s = 0; s < scenes.size(); ++s) {
    Fields(scenes[s], at("scenes", s)).indices("nodes", "nodes", nodes.size());
  }
  for (size_t n = 0; n < nodes.size(); ++n) {
    const Fields node(nodes[n], at("nodes", n));
    node.indices("children", "nodes", nodes.size());
    node.index("mesh", "meshes", meshes.size());
    const double inf = std::numeric_limits<double>::infinity();
    node.numbers("matrix", 16, -inf, inf);
    node.numbers("translation", 3, -inf, inf);
    node.numbers("rotation", 4, -1.0, 1.0);
    node.numbers("scale", 3, -inf, inf);
    if (node.has("matrix") &&
        (node.has("translation") || node.has("rotation") || node.has("scale"))) {
      fail(node.where() + ": has both matrix and translation/rotation/scale");
    }
  }
  for (size_t m = 0; m < meshes.size(); ++m) {
    const Fields mesh(meshes[m], at("meshes", m));
    const json* primitives = mesh.get("primitives");
    if (primitives == nullptr) fail(mesh.field("primitives") + ": is missing");
    if (!primitives->is_array() || primitives->empty()) {
      fail(mesh.field("primitives") + ": needs at least one primitive");
    }
    for (size_t p = 0; p < primitives->size(); ++p) {
      const Fields prim((*primitives)[p], mesh.where() + "." + at("primitives", p));
      const json* attributes = prim.get("attributes");
      if (attributes == nullptr) fail(prim.field("attributes") + ": is missing");
      const Fields attrs(*attributes, prim.field("attributes"));
      for (const auto& [semantic, value] : attributes->items()) {
        attrs.index(semantic.c_str(), "accessors", accessors.size(), true);
      }
      prim.index("indices", "accessors", accessors.size());
      prim.integer("mode", 0, 6);
      prim.index("material", "materials", materials.size());
    }
  }
  for (size_t m = 0; m < materials.size(); ++m) {
    const Fields material(materials[m], at("materials", m));
    if (const json* pbr = material.get("pbrMetallicRoughness")) {
      const Fields fields(*pbr, material.field("pbrMetallicRoughness"));
      fields.numbers("baseColorFactor", 4, 0.0, 1.0);
      if (const json* info = fields.get("baseColorTexture")) {
        const Fields texture_info(*info, fields.field("baseColorTexture"));
        texture_info.index("index", "textures", textures.size(), true);
        texture_info.integer("texCoord", 0, Fields::kNoMax);
      }
    }
  }
  for (size_t t = 0; t < textures.size(); ++t) {
    const Fields texture(textures[t], at("textures", t));
    texture.index("source", "images", images.size());
    texture.index("sampler", "samplers", samplers.size());
  }
  const auto check_uri = [&](const Fields& owner) {
    const std::optional<std::string> uri = owner.string("uri");
    if (!uri || tinygltf::IsDataURI(*uri)) return;
    const std::string field = owner.field("uri") + " " + in_quotes(*uri);
    const std::optional<std::string> decoded = percent_decoded(*uri);
    if (!decoded) fail(field + ": has a malformed percent escape");
    std::vector<std::string> names;
    if (const auto refusal = split_relative(*decoded, true, names)) fail(field + ": " + *refusal);
    uri_fields.emplace(*decoded, field);
  };
  for (size_t i = 0; i < images.size(); ++i) {
    const Fields image(images[i], at("images", i));
    if (image.has("uri") == image.has("bufferView")) {
      fail(image.where() + ": needs exactly one of uri and bufferView");
    }
    check_uri(image);
    image.index("bufferView", "bufferViews", buffer_views.size());
    const std::optional<std::string> mime = image.string("mimeType");
    if (!mime && image.has("bufferView"))
      fail(image.field("mimeType") + ": needed with a bufferView");
    if (mime && *mime != "image/png" && *mime != "image/jpeg") {
      fail(image.field("mimeType") + ": " + in_quotes(*mime) +
           " is neither image/png nor image/jpeg");
    }
  }
  // The fields of the accessors that the mesh checks below read.
  struct AccessorInfo {
    int64_t component_type = 0;
    int components = 0;
    std::string type;
    bool normalized = false;
  };
  std::vector<AccessorInfo> accessor_info(accessors.size());
  for (size_t a = 0; a < accessors.size(); ++a) {
    const Fields accessor(accessors[a], at("accessors", a));
    AccessorInfo& info = accessor_info[a];
    const std::optional<int64_t> view =
        accessor.index("bufferView", "bufferViews", buffer_views.size());
    const std::optional<int64_t> offset = accessor.integer("byteOffset", 0, Fields::kNoMax);
    info.component_type = *accessor.integer("componentType", 0, Fields::kNoMax, true);
    if (component_type_name(info.component_type) == nullptr) {
      fail(accessor.field("componentType") + ": " + std::to_string(info.component_type) +
           " is not a glTF 2.0 component type");
    }
    const int64_t count = *accessor.integer("count", 1, Fields::kNoMax, true);
    info.type = *accessor.string("type", true);
    info.components = accessor_components(info.type);
    if (info.components == 0) {
      fail(accessor.field("type") + ": " + in_quotes(info.type) +
           " is not a glTF 2.0 accessor type");
    }
    info.normalized = accessor.boolean("normalized");
    if (info.normalized && (info.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                            info.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
      fail(accessor.field("normalized") + ": a " + component_type_name(info.component_type) +
           " accessor cannot be normalized");
    }
    const int size = component_bytes(info.component_type);
    if (offset && !view)
      fail(accessor.field("byteOffset") + ": must not be given without a bufferView");
    if (offset && *offset % size != 0) {
      fail(accessor.field("byteOffset") + ": " + std::to_string(*offset) +
           " is not a multiple of the component size (" + std::to_string(size) + " bytes)");
    }
    if (view) {
      const json& bv = buffer_views[static_cast<size_t>(*view)];
      const int64_t view_offset =
          bv.is_object() && bv.contains("byteOffset") && bv["byteOffset"].is_number_integer()
              ? bv["byteOffset"].get<int64_t>()
              : 0;
      const int64_t start = view_offset + offset.value_or(0);
      if (start % size != 0) {
        fail(accessor.where() + ": starts at byte " + std::to_string(start) +
             " of its buffer, not a multiple of the component size (" + std::to_string(size) +
             " bytes)");
      }
    }
    const std::string what = " (" + info.type + ")";
    const double inf = std::numeric_limits<double>::infinity();
    const size_t components = static_cast<size_t>(info.components);
    accessor.numbers("min", components, -inf, inf, what);
    accessor.numbers("max", components, -inf, inf, what);
    if (const json* sparse_json = accessor.get("sparse")) {
      const Fields sparse(*sparse_json, accessor.field("sparse"));
      const int64_t sparse_count = *sparse.integer("count", 1, Fields::kNoMax, true);
      if (sparse_count > count) {
        fail(sparse.field("count") + ": " + std::to_string(sparse_count) +
             " is more than the accessor's count (" + std::to_string(count) + ")");
      }
      const json* indices = sparse.get("indices");
      if (indices == nullptr) fail(sparse.field("indices") + ": is missing");
      const Fields sparse_indices(*indices, sparse.field("indices"));
      sparse_indices.index("bufferView", "bufferViews", buffer_views.size(), true);
      sparse_indices.integer("byteOffset", 0, Fields::kNoMax);
      const int64_t index_type = *sparse_indices.integer("componentType", 0, Fields::kNoMax, true);
      if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
          index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        fail(sparse_indices.field("componentType") + ": " + std::to_string(index_type) +
             " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
      }
      const json* values = sparse.get("values");
      if (values == nullptr) fail(sparse.field("values") + ": is missing");
      const Fields sparse_values(*values, sparse.field("values"));
      sparse_values.index("bufferView", "bufferViews", buffer_views.size(), true);
      sparse_values.integer("byteOffset", 0, Fields::kNoMax);
    }
  }
  std::vector<int64_t> buffer_lengths(buffers.size());
  for (size_t b = 0; b < buffers.size(); ++b) {
    const Fields buffer(buffers[b], at("buffers", b));
    buffer_lengths[b] = *buffer.integer("byteLength", 1, Fields::kNoMax, true);
    check_uri(buffer);
  }
  for (size_t v = 0; v < buffer_views.size(); ++v) {
    const Fields view(buffer_views[v], at("bufferViews", v));
    const auto buffer = static_cast<size_t>(*view.index("buffer", "buffers", buffers.size(), true));
    const int64_t offset = view.integer("byteOffset", 0, Fields::kNoMax).value_or(0);
    const int64_t length = *view.integer("byteLength", 1, Fields::kNoMax, true);
    if (const std::optional<int64_t> stride = view.integer("byteStride", 4, 252)) {
      if (*stride % 4 != 0) {
        fail(view.field("byteStride") + ": " + std::to_string(*stride) + " is not a multiple of 4");
      }
    }
    if (offset > buffer_lengths[buffer] || length > buffer_lengths[buffer] - offset) {
      fail(view.where() + ": bytes " + std::to_string(offset) + "+" + std::to_string(length) +
           " lie outside " + at("buffers", buffer) + " (" + std::to_string(buffer_lengths[buffer]) +
           " bytes)");
    }
  }
  // What each primitive's attributes and indices hold, now that every accessor is known good.
  for (size_t m = 0; m < meshes.size(); ++m) {
    const json& primitives = meshes[m]["primitives"];
    for (size_t p = 0; p < primitives.size(); ++p) {
      const std::string where = at("meshes", m) + "." + at("primitives", p);
      for (const auto& [semantic, value] : primitives[p]["attributes"].items()) {
        const AttributeRule* rule = attribute_rule(semantic);
        if (rule == nullptr) continue;  // an application-specific "_NAME", or unknown
        const auto a = value.get<size_t>();
        const AccessorInfo& info = accessor_info[a];
        const bool unsigned_small = info.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                    info.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        const bool component_ok =
            (rule->floats && info.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT) ||
            (rule->normalized_ints && unsigned_small && info.normalized) ||
            (rule->plain_ints && unsigned_small && !info.normalized);
        if (!component_ok || std::find(rule->components.begin(), rule->components.end(),
                                       info.components) == rule->components.end()) {
          fail(where + ".attributes." + semantic + ": " + at("accessors", a) + " is " +
               (info.normalized ? "normalized " : "") + component_type_name(info.component_type) +
               " " + info.type + ", " + semantic + " must be " + rule->allowed);
        }
      }
      if (primitives[p].contains("indices")) {
        const auto a = primitives[p]["indices"].get<size_t>();
        const AccessorInfo& info = accessor_info[a];
        if (info.type != "SCALAR" || info.normalized ||
            (info.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
             info.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             info.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
          fail(where + ".indices: " + at("accessors", a) + " is " +
               (info.normalized ? "normalized " : "") + component_type_name(info.component_type) +
               " " + info.type +
               ", indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT SCALAR");
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// Accessors

// The bytes of buffer view `index`, checked to lie inside the buffer's data as loaded.
std::span<const uint8_t> buffer_view_data(const tinygltf::Model& model, int index,
                                          const std::string& where) {
  if (index < 0 || static_cast<size_t>(index) >= model.bufferViews.size()) {
    fail(where + ": bufferView " + std::to_string(index) + " does not exist (the file has " +
         std::to_string(model.bufferViews.size()) + ")");
  }
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(index)];
  const std::string bv_name = at("bufferViews", static_cast<size_t>(index));
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size()) {
    fail(bv_name + ": buffer " + std::to_string(bv.buffer) + " does not exist (the file has " +
         std::to_string(model.buffers.size()) + ")");
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(bv.buffer)].data;
  if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset) {
    fail(bv_name + ": bytes " + std::to_string(bv.byteOffset) + "+" +
         std::to_string(bv.byteLength) + " lie outside buffer " + std::to_string(bv.buffer) +
         " of " + std::to_string(data.size()) + " bytes");
  }
  return {data.data() + bv.byteOffset, bv.byteLength};
}

// No accessor is read with more elements, whatever the limits (size arithmetic stays small).
constexpr size_t kMaxAccessorCount = size_t{1} << 28;

// A validated accessor: every element lies inside its buffer. Its types are the spec's
// (check_spec refused the rest).
struct AccessorView {
  const uint8_t* base = nullptr;  // null: no buffer view, all elements are zero (spec)
  size_t stride_bytes = 0;
  size_t count = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;
};

AccessorView view_accessor(const tinygltf::Model& model, int index, const std::string& where) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    fail(where + ": accessor " + std::to_string(index) + " does not exist (the file has " +
         std::to_string(model.accessors.size()) + ")");
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  const std::string name = at("accessors", static_cast<size_t>(index));
  const int component_bytes =
      tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (component_bytes <= 0 || components <= 0) fail(name + ": unknown componentType or type");
  if (a.sparse.isSparse) fail(name + ": sparse accessors are not supported for mesh data");
  // Callers charge the count to the asset's budget before allocating; this bound only keeps
  // the size arithmetic below far from overflow.
  if (a.count > kMaxAccessorCount) {
    fail(name + ": count " + std::to_string(a.count) + " is more than any accessor may have (" +
         std::to_string(kMaxAccessorCount) + ")");
  }

  AccessorView view;
  view.count = a.count;
  view.component_type = a.componentType;
  view.components = components;
  view.normalized = a.normalized;
  const size_t element_bytes = static_cast<size_t>(component_bytes) * components;
  if (a.bufferView < 0) {
    view.stride_bytes = element_bytes;
    return view;
  }
  const std::span<const uint8_t> data = buffer_view_data(model, a.bufferView, name);
  const std::string bv_name = at("bufferViews", static_cast<size_t>(a.bufferView));
  const size_t byte_stride = model.bufferViews[static_cast<size_t>(a.bufferView)].byteStride;
  const size_t stride = byte_stride == 0 ? element_bytes : byte_stride;
  if (stride < element_bytes) {
    fail(bv_name + ": byteStride " + std::to_string(byte_stride) + " is less than " + name + "'s " +
         std::to_string(element_bytes) + "-byte elements");
  }
  if (a.count > 0) {
    // Overflow-free: count <= kMaxAccessorCount and stride <= 252.
    const size_t needed = a.byteOffset > data.size()
                              ? std::numeric_limits<size_t>::max()
                              : a.byteOffset + stride * (a.count - 1) + element_bytes;
    if (a.byteOffset > data.size() || needed > data.size()) {
      fail(name + ": " + std::to_string(a.count) + " elements from byte " +
           std::to_string(a.byteOffset) + " run past " + bv_name + " (" +
           std::to_string(data.size()) + " bytes)");
    }
  }
  view.base = data.data() + a.byteOffset;
  view.stride_bytes = stride;
  return view;
}

// Every sparse accessor, used or not: its indices strictly increasing and below the
// accessor's count, its index and value bytes inside their buffer views (spec 3.6.2.3).
void check_sparse_accessors(const tinygltf::Model& model) {
  for (size_t i = 0; i < model.accessors.size(); ++i) {
    const tinygltf::Accessor& a = model.accessors[i];
    if (!a.sparse.isSparse) continue;
    const std::string where = at("accessors", i) + ".sparse";
    const auto count = static_cast<size_t>(a.sparse.count);  // 1 .. a.count (check_spec)
    const int index_type = a.sparse.indices.componentType;
    const size_t index_bytes = index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                               : index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                                                                      : 4;
    const auto within = [&](int view, int offset, size_t bytes, const std::string& part) {
      const std::span<const uint8_t> data = buffer_view_data(model, view, where + "." + part);
      if (offset < 0 || static_cast<size_t>(offset) > data.size() ||
          bytes > data.size() - static_cast<size_t>(offset)) {
        fail(where + "." + part + ": " + std::to_string(count) + " entries from byte " +
             std::to_string(offset) + " run past " + at("bufferViews", static_cast<size_t>(view)) +
             " (" + std::to_string(data.size()) + " bytes)");
      }
      return data.data() + offset;
    };
    const uint8_t* indices = within(a.sparse.indices.bufferView, a.sparse.indices.byteOffset,
                                    count * index_bytes, "indices");
    const size_t element_bytes =
        static_cast<size_t>(
            tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType))) *
        static_cast<size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
    within(a.sparse.values.bufferView, a.sparse.values.byteOffset, count * element_bytes, "values");
    uint64_t previous = 0;
    for (size_t k = 0; k < count; ++k) {
      uint32_t index = 0;
      std::memcpy(&index, indices + k * index_bytes, index_bytes);  // little-endian host
      if (k > 0 && index <= previous) {
        fail(where + ".indices: index " + std::to_string(index) + " at " + std::to_string(k) +
             " is not above the one before it (" + std::to_string(previous) + ")");
      }
      if (index >= a.count) {
        fail(where + ".indices: index " + std::to_string(index) + " at " + std::to_string(k) +
             " is not below the accessor's count (" + std::to_string(a.count) + ")");
      }
      previous = index;
    }
  }
}

// What one asset's meshes may allocate: every mesh as read plus every node's copy of it.
// Charged before each allocation, so a file that declares too much is refused up front.
struct GeometryBudget {
  size_t max_vertices = kMaxGeometryVertices;
  size_t max_indices = kMaxGeometryIndices;
  size_t vertices = 0;
  size_t indices = 0;

  void take(size_t new_vertices, size_t new_indices, const std::string& where) {
    if (new_vertices > max_vertices - vertices) {
      fail(where + ": " + std::to_string(new_vertices) +
           " vertices would take the asset past its limit of " + std::to_string(max_vertices) +
           " vertices");
    }
    if (new_indices > max_indices - indices) {
      fail(where + ": " + std::to_string(new_indices) +
           " triangle indices would take the asset past its limit of " +
           std::to_string(max_indices) + " indices");
    }
    vertices += new_vertices;
    indices += new_indices;
  }
};

// Component c of element i as a float, normalised integers mapped to [0, 1] or [-1, 1].
float component_float(const AccessorView& v, size_t i, int c) {
  if (v.base == nullptr) return 0.0f;
  const uint8_t* p = v.base + i * v.stride_bytes;
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p + 4 * c, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const float x = p[c];
      return v.normalized ? x / 255.0f : x;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t x;
      std::memcpy(&x, p + c, 1);
      return v.normalized ? std::max(static_cast<float>(x) / 127.0f, -1.0f) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t x;
      std::memcpy(&x, p + 2 * c, 2);
      return v.normalized ? static_cast<float>(x) / 65535.0f : x;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t x;
      std::memcpy(&x, p + 2 * c, 2);
      return v.normalized ? std::max(static_cast<float>(x) / 32767.0f, -1.0f) : x;
    }
    default:
      fail("accessor component type " + std::to_string(v.component_type) + " cannot be read");
  }
}

uint32_t index_value(const AccessorView& v, size_t i) {
  if (v.base == nullptr) return 0;
  const uint8_t* p = v.base + i * v.stride_bytes;
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    default: {
      uint32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
  }
}

// Reads a FLOAT VEC3 accessor (check_spec made POSITION and NORMAL so) of `count` elements.
std::vector<glm::vec3> read_vec3(const tinygltf::Model& model, int index,
                                 const std::string& where) {
  const AccessorView v = view_accessor(model, index, where);
  std::vector<glm::vec3> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    out[i] = {component_float(v, i, 0), component_float(v, i, 1), component_float(v, i, 2)};
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z)) {
      fail(where + ": accessor " + std::to_string(index) + " element " + std::to_string(i) +
           " is not finite");
    }
  }
  return out;
}

size_t accessor_count(const tinygltf::Model& model, int index, const std::string& where) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    fail(where + ": accessor " + std::to_string(index) + " does not exist (the file has " +
         std::to_string(model.accessors.size()) + ")");
  }
  return model.accessors[static_cast<size_t>(index)].count;
}

// Every position inside the accessor's declared min/max (required for POSITION, spec 3.7.2.1),
// allowing for the rounding of a writer that prints floats with fewer digits.
void check_within_min_max(const tinygltf::Model& model, int index,
                          const std::vector<glm::vec3>& positions, const std::string& where) {
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  if (a.minValues.size() != 3 || a.maxValues.size() != 3) {
    fail(at("accessors", static_cast<size_t>(index)) + ": a POSITION accessor needs min and max");
  }
  for (size_t i = 0; i < positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double x = positions[i][k];
      const double lo = a.minValues[static_cast<size_t>(k)];
      const double hi = a.maxValues[static_cast<size_t>(k)];
      const double slack_lo = 1e-4 * std::max(1.0, std::abs(lo));
      const double slack_hi = 1e-4 * std::max(1.0, std::abs(hi));
      if (x < lo - slack_lo || x > hi + slack_hi) {
        fail(where + ": element " + std::to_string(i) + " (" + format_double(positions[i].x) +
             ", " + format_double(positions[i].y) + ", " + format_double(positions[i].z) +
             ") lies outside " + at("accessors", static_cast<size_t>(index)) + ".min/max");
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// Meshes

std::vector<uint32_t> triangle_indices(const tinygltf::Model& model,
                                       const tinygltf::Primitive& prim, size_t vertex_count,
                                       GeometryBudget& budget, const std::string& where) {
  std::vector<uint32_t> list;
  if (prim.indices >= 0 || prim.indices < -1) {
    const std::string field = where + ".indices";
    budget.take(0, accessor_count(model, prim.indices, field), field);
    const AccessorView v = view_accessor(model, prim.indices, field);
    // The spec reserves each type's largest value for primitive restart.
    const uint32_t restart = v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 0xFFu
                             : v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                 ? 0xFFFFu
                                 : 0xFFFFFFFFu;
    list.resize(v.count);
    for (size_t i = 0; i < v.count; ++i) {
      list[i] = index_value(v, i);
      if (list[i] == restart) {
        fail(field + ": index " + std::to_string(list[i]) + " at " + std::to_string(i) +
             " is the primitive restart value, which glTF does not allow");
      }
      if (list[i] >= vertex_count) {
        fail(field + ": index " + std::to_string(list[i]) + " at " + std::to_string(i) +
             " is out of range (" + std::to_string(vertex_count) + " vertices)");
      }
    }
  } else {
    budget.take(0, vertex_count, where);
    list.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i)
      list[i] = static_cast<uint32_t>(i);
  }

  std::vector<uint32_t> triangles;
  const size_t fan_or_strip_indices = list.size() < 3 ? 0 : 3 * (list.size() - 2);
  switch (prim.mode) {
    case -1:  // tinygltf's "not given"; the spec default is TRIANGLES
    case TINYGLTF_MODE_TRIANGLES:
      if (list.size() % 3 != 0) {
        fail(where + ": " + std::to_string(list.size()) +
             " triangle indices is not a multiple of 3");
      }
      triangles = std::move(list);
      break;
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      budget.take(0, fan_or_strip_indices, where);
      triangles.reserve(fan_or_strip_indices);
      for (size_t i = 2; i < list.size(); ++i) {
        // Every other triangle of a strip is wound the other way round.
        if (i % 2 == 0) {
          triangles.insert(triangles.end(), {list[i - 2], list[i - 1], list[i]});
        } else {
          triangles.insert(triangles.end(), {list[i - 1], list[i - 2], list[i]});
        }
      }
      break;
    case TINYGLTF_MODE_TRIANGLE_FAN:
      budget.take(0, fan_or_strip_indices, where);
      triangles.reserve(fan_or_strip_indices);
      for (size_t i = 2; i < list.size(); ++i) {
        triangles.insert(triangles.end(), {list[0], list[i - 1], list[i]});
      }
      break;
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
      break;  // no surface: a prop draws triangles only
    default:
      fail(where + ": unknown mode " + std::to_string(prim.mode));
  }
  return triangles;
}

// Area-weighted face normals summed at each vertex.
std::vector<glm::vec3> generate_normals(const std::vector<glm::vec3>& positions,
                                        const std::vector<uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3& a = positions[indices[t]];
    const glm::vec3& b = positions[indices[t + 1]];
    const glm::vec3& c = positions[indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);  // length = twice the area
    for (size_t k = 0; k < 3; ++k)
      normals[indices[t + k]] += n;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 1e-20f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

MeshPart load_primitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                        GeometryBudget& budget, const std::string& where) {
  MeshPart part;
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) fail(where + ": no POSITION attribute");
  const std::string position_field = where + ".POSITION";
  const size_t vertex_count = accessor_count(model, position->second, position_field);
  budget.take(vertex_count, 0,
              position_field + ": " + at("accessors", static_cast<size_t>(position->second)));
  part.positions_m = read_vec3(model, position->second, position_field);
  check_within_min_max(model, position->second, part.positions_m, position_field);

  const auto normal = prim.attributes.find("NORMAL");
  if (normal != prim.attributes.end()) {
    const size_t normals = accessor_count(model, normal->second, where + ".NORMAL");
    if (normals != vertex_count) {
      fail(where + ".NORMAL: " + std::to_string(normals) + " normals for " +
           std::to_string(vertex_count) + " positions");
    }
    part.normals = read_vec3(model, normal->second, where + ".NORMAL");
  }
  const auto uv = prim.attributes.find("TEXCOORD_0");
  if (uv != prim.attributes.end()) {
    const AccessorView v = view_accessor(model, uv->second, where + ".TEXCOORD_0");
    if (v.count != vertex_count) {
      fail(where + ".TEXCOORD_0: " + std::to_string(v.count) + " coordinates for " +
           std::to_string(vertex_count) + " positions");
    }
    part.uv0.resize(v.count);
    for (size_t i = 0; i < v.count; ++i) {
      part.uv0[i] = {component_float(v, i, 0), component_float(v, i, 1)};
      if (!std::isfinite(part.uv0[i].x) || !std::isfinite(part.uv0[i].y)) {
        fail(where + ".TEXCOORD_0: element " + std::to_string(i) + " is not finite");
      }
    }
  }
  if (prim.material < -1 || prim.material >= static_cast<int>(model.materials.size())) {
    fail(where + ": material " + std::to_string(prim.material) + " does not exist (the file has " +
         std::to_string(model.materials.size()) + ")");
  }
  part.material = prim.material;
  part.indices = triangle_indices(model, prim, vertex_count, budget, where);
  if (part.normals.empty()) {
    part.normals = generate_normals(part.positions_m, part.indices);
    part.normals_generated = true;
  }
  return part;
}

// ---------------------------------------------------------------------------------------
// Nodes

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

glm::mat4 local_transform(const tinygltf::Node& node, const std::string& where) {
  if (!all_finite(node.matrix) || !all_finite(node.translation) || !all_finite(node.rotation) ||
      !all_finite(node.scale)) {
    fail(where + ": transform is not finite");
  }
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) fail(where + ": matrix needs 16 numbers");
    glm::mat4 m(1.0f);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r)
        m[c][r] = static_cast<float>(node.matrix[c * 4 + r]);
    }
    return m;
  }
  glm::mat4 m(1.0f);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) fail(where + ": translation needs 3 numbers");
    m = glm::translate(m, glm::vec3(static_cast<float>(node.translation[0]),
                                    static_cast<float>(node.translation[1]),
                                    static_cast<float>(node.translation[2])));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) fail(where + ": rotation needs 4 numbers");
    // glTF stores quaternions as (x, y, z, w); glm's constructor takes w first.
    glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    const float length = glm::length(q);
    if (length < 1e-6f) fail(where + ": rotation is a zero quaternion");
    m = m * glm::mat4_cast(q / length);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) fail(where + ": scale needs 3 numbers");
    m = glm::scale(m,
                   glm::vec3(static_cast<float>(node.scale[0]), static_cast<float>(node.scale[1]),
                             static_cast<float>(node.scale[2])));
  }
  return m;
}

// A copy of a mesh part in the asset frame.
MeshPart transformed(const MeshPart& local, const glm::mat4& world) {
  MeshPart part = local;
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
  for (glm::vec3& p : part.positions_m)
    p = glm::vec3(world * glm::vec4(p, 1.0f));
  for (glm::vec3& nrm : part.normals) {
    const glm::vec3 t = normal_matrix * nrm;
    const float length = glm::length(t);
    nrm = length > 1e-20f && std::isfinite(length) ? t / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  // A mirroring transform turns the faces inside out; swap the winding back.
  if (glm::determinant(glm::mat3(world)) < 0.0f) {
    for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      std::swap(part.indices[t + 1], part.indices[t + 2]);
    }
  }
  return part;
}

// Each node's parent (-1: none), checked to form what the spec requires (3.5.3): disjoint
// strict trees, so no node is a child of two nodes and no chain of parents comes back round.
// Found without recursion, so a chain of 100,000 nodes costs no stack.
std::vector<int> node_parents(const tinygltf::Model& model) {
  const size_t count = model.nodes.size();
  std::vector<int> parent(count, -1);
  for (size_t n = 0; n < count; ++n) {
    for (int child : model.nodes[n].children) {
      if (child < 0 || static_cast<size_t>(child) >= count) {
        fail(at("nodes", n) + ".children: node " + std::to_string(child) +
             " does not exist (the file has " + std::to_string(count) + ")");
      }
      const auto c = static_cast<size_t>(child);
      if (parent[c] >= 0) {
        fail(at("nodes", c) + ": is a child of both " +
             at("nodes", static_cast<size_t>(parent[c])) + " and " + at("nodes", n));
      }
      parent[c] = static_cast<int>(n);
    }
  }
  // Walk up from every node; with one parent each, a walk that meets itself is a cycle.
  enum : uint8_t { kUnseen, kOnWalk, kReachesRoot };
  std::vector<uint8_t> state(count, kUnseen);
  std::vector<size_t> walk;
  for (size_t start = 0; start < count; ++start) {
    walk.clear();
    size_t n = start;
    while (state[n] == kUnseen) {
      state[n] = kOnWalk;
      walk.push_back(n);
      if (parent[n] < 0) break;
      n = static_cast<size_t>(parent[n]);
    }
    if (state[n] == kOnWalk && parent[n] >= 0) {
      fail(at("nodes", n) + ": the node hierarchy has a cycle through this node");
    }
    for (size_t w : walk)
      state[w] = kReachesRoot;
  }
  return parent;
}

// Bakes every node's world transform into copies of its mesh's parts, depth first from the
// roots in file order, with an explicit stack.
void flatten_nodes(const tinygltf::Model& model, const std::vector<size_t>& roots,
                   const std::vector<std::vector<MeshPart>>& mesh_parts, GeometryBudget& budget,
                   Asset& asset) {
  struct Pending {
    size_t node;
    glm::mat4 parent_world;
  };
  std::vector<Pending> stack;
  for (auto r = roots.rbegin(); r != roots.rend(); ++r)
    stack.push_back({*r, glm::mat4(1.0f)});
  while (!stack.empty()) {
    const Pending pending = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[pending.node];
    const std::string where = at("nodes", pending.node);
    const glm::mat4 world = pending.parent_world * local_transform(node, where);
    if (node.mesh >= 0 || node.mesh < -1) {
      if (node.mesh >= static_cast<int>(model.meshes.size()) || node.mesh < 0) {
        fail(where + ": mesh " + std::to_string(node.mesh) + " does not exist (the file has " +
             std::to_string(model.meshes.size()) + ")");
      }
      const std::vector<MeshPart>& parts = mesh_parts[static_cast<size_t>(node.mesh)];
      size_t vertices = 0;
      size_t indices = 0;
      for (const MeshPart& local : parts) {
        vertices += local.positions_m.size();
        indices += local.indices.size();
      }
      budget.take(vertices, indices,
                  where + ": placing " + at("meshes", static_cast<size_t>(node.mesh)));
      for (const MeshPart& local : parts)
        asset.parts.push_back(transformed(local, world));
    }
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
      stack.push_back({static_cast<size_t>(*c), world});
  }
}

// ---------------------------------------------------------------------------------------
// Materials and textures

TextureImage decode_texture(const tinygltf::Image& image, const std::string& where) {
  if (image.width <= 0 || image.height <= 0 || image.component < 1 || image.component > 4 ||
      (image.bits != 8 && image.bits != 16)) {
    fail(where + ": could not be decoded");
  }
  const size_t bytes_per_channel = static_cast<size_t>(image.bits) / 8;
  const size_t pixels = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  const size_t channels = static_cast<size_t>(image.component);
  if (image.image.size() != pixels * channels * bytes_per_channel) {
    fail(where + ": decoded size does not match " + std::to_string(image.width) + "x" +
         std::to_string(image.height));
  }
  TextureImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgba8.resize(pixels * 4);
  for (size_t p = 0; p < pixels; ++p) {
    uint8_t c[4] = {0, 0, 0, 255};
    for (size_t k = 0; k < channels; ++k) {
      // 16-bit channels keep their high byte (little-endian storage).
      c[k] = image.image[(p * channels + k) * bytes_per_channel + (bytes_per_channel - 1)];
    }
    if (channels <= 2) {  // grey (+ alpha)
      c[3] = channels == 2 ? c[1] : uint8_t{255};
      c[1] = c[2] = c[0];
    }
    std::memcpy(&out.rgba8[p * 4], c, 4);
  }
  return out;
}

void load_materials(const tinygltf::Model& model, Asset& asset) {
  std::map<int, int> texture_of_image;
  for (size_t m = 0; m < model.materials.size(); ++m) {
    const tinygltf::Material& src = model.materials[m];
    const std::string where = at("materials", m);
    Material mat;
    mat.name = src.name;
    mat.double_sided = src.doubleSided;
    const std::vector<double>& f = src.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4 || !all_finite(f)) fail(where + ": baseColorFactor needs 4 finite numbers");
    mat.base_color_factor = glm::vec4(static_cast<float>(f[0]), static_cast<float>(f[1]),
                                      static_cast<float>(f[2]), static_cast<float>(f[3]));
    const int texture = src.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0 || texture < -1) {
      if (texture < 0 || static_cast<size_t>(texture) >= model.textures.size()) {
        fail(where + ": baseColorTexture " + std::to_string(texture) +
             " does not exist (the file has " + std::to_string(model.textures.size()) + ")");
      }
      const int source = model.textures[static_cast<size_t>(texture)].source;
      if (source < 0 || static_cast<size_t>(source) >= model.images.size()) {
        fail(at("textures", static_cast<size_t>(texture)) + ": image " + std::to_string(source) +
             " does not exist (the file has " + std::to_string(model.images.size()) + ")");
      }
      auto [it, inserted] =
          texture_of_image.try_emplace(source, static_cast<int>(asset.textures.size()));
      if (inserted) {
        asset.textures.push_back(decode_texture(model.images[static_cast<size_t>(source)],
                                                at("images", static_cast<size_t>(source))));
      }
      mat.base_color_texture = it->second;
    }
    asset.materials.push_back(std::move(mat));
  }
}

Asset convert(const tinygltf::Model& model, const AssetLimits& limits) {
  Asset asset;
  load_materials(model, asset);
  check_sparse_accessors(model);

  // Every mesh is read (and so validated) whether or not a node uses it.
  GeometryBudget budget{limits.geometry_vertices, limits.geometry_indices};
  std::vector<std::vector<MeshPart>> mesh_parts(model.meshes.size());
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      mesh_parts[m].push_back(load_primitive(model, model.meshes[m].primitives[p], budget,
                                             at("meshes", m) + "." + at("primitives", p)));
    }
  }

  const std::vector<int> parent = node_parents(model);
  std::vector<size_t> roots;
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (static_cast<size_t>(scene) >= model.scenes.size()) {
      fail("scene " + std::to_string(scene) + " does not exist (the file has " +
           std::to_string(model.scenes.size()) + ")");
    }
    const std::string where = at("scenes", static_cast<size_t>(scene)) + ".nodes";
    for (int root : model.scenes[static_cast<size_t>(scene)].nodes) {
      if (root < 0 || static_cast<size_t>(root) >= model.nodes.size()) {
        fail(where + ": node " + std::to_string(root) + " does not exist (the file has " +
             std::to_string(model.nodes.size()) + ")");
      }
      const auto r = static_cast<size_t>(root);
      if (parent[r] >= 0) {
        fail(where + ": " + at("nodes", r) + " is a child of " +
             at("nodes", static_cast<size_t>(parent[r])) + ", not a root");
      }
      roots.push_back(r);
    }
  } else {
    // No scene: the file is a library of meshes; show the root nodes (no node's child).
    for (size_t n = 0; n < model.nodes.size(); ++n) {
      if (parent[n] < 0) roots.push_back(n);
    }
  }
  flatten_nodes(model, roots, mesh_parts, budget, asset);

  bool first = true;
  for (const MeshPart& part : asset.parts) {
    for (const glm::vec3& p : part.positions_m) {
      asset.bounds_min_m = first ? p : glm::min(asset.bounds_min_m, p);
      asset.bounds_max_m = first ? p : glm::max(asset.bounds_max_m, p);
      first = false;
    }
  }
  return asset;
}

// ---------------------------------------------------------------------------------------
// tinygltf's file and image callbacks: every external file and every image goes through them

// One load's state, shared with tinygltf's callbacks through their user-data pointer.
struct LoadContext {
  AssetLimits limits;
  std::filesystem::path asset_folder;             // external files are read from here or below
  std::string uri_prefix;                         // asset_folder as tinygltf joins it to a URI
  std::map<std::string, std::string> uri_fields;  // decoded URI -> its field, for errors
  size_t bytes_read = 0;                          // against limits.read_bytes
  size_t texture_pixels = 0;                      // against limits.texture_pixels
  const tinygltf::Model* model = nullptr;
  std::optional<std::string> failure;  // the first refusal inside a callback
  // The file the last FileExists read, handed over by ReadWholeFile (so it is read once).
  std::string read_path;
  std::vector<uint8_t> read_bytes;

  void refuse(std::string reason) {
    if (!failure) failure = std::move(reason);
  }
};

// tinygltf looks for a URI under the asset's folder and then under "."; only the first counts.
bool file_exists(const std::string& joined, void* user_data) {
  auto& ctx = *static_cast<LoadContext*>(user_data);
  if (joined.compare(0, ctx.uri_prefix.size(), ctx.uri_prefix) != 0) return false;
  const std::string uri = joined.substr(ctx.uri_prefix.size());
  const auto field = ctx.uri_fields.find(uri);
  const std::string shown = field != ctx.uri_fields.end() ? field->second : "uri " + in_quotes(uri);
  std::vector<std::string> names;
  if (const auto refusal = split_relative(uri, true, names)) {
    ctx.refuse(shown + ": " + *refusal);
    return false;
  }
  ctx.read_bytes.clear();
  if (const auto refusal = read_below(
          ctx.asset_folder, names, ctx.limits.read_bytes - ctx.bytes_read,
          "would take the asset past the " + size_text(ctx.limits.read_bytes) + " it may read",
          ctx.read_bytes)) {
    ctx.refuse(shown + ": " + *refusal);
    return false;
  }
  ctx.bytes_read += ctx.read_bytes.size();
  ctx.read_path = joined;
  return true;
}

std::string expand_file_path(const std::string& path, void*) {
  return path;  // no ~ or variables: a URI is a path below the asset's folder
}

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user_data) {
  auto& ctx = *static_cast<LoadContext*>(user_data);
  if (path != ctx.read_path) {
    if (err) *err += "not checked before reading";
    return false;
  }
  *out = std::move(ctx.read_bytes);
  ctx.read_path.clear();
  return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "loading writes nothing";
  return false;
}

bool is_png_or_jpeg(const unsigned char* bytes, int size) {
  static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  static constexpr uint8_t kJpeg[3] = {0xFF, 0xD8, 0xFF};
  return (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) ||
         (size >= 3 && std::memcmp(bytes, kJpeg, 3) == 0);
}

// Checks an image's size from its header against the limits, then decodes it with tinygltf's
// own loader (stb_image), which would otherwise allocate whatever the header asks for.
bool load_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn,
                int required_width, int required_height, const unsigned char* bytes, int size,
                void* user_data) {
  auto& ctx = *static_cast<LoadContext*>(user_data);
  const std::string where = at("images", static_cast<size_t>(index));
  try {
    if (image->bufferView >= 0) {
      // tinygltf hands over &buffer.data[byteOffset] without checking the view's range.
      buffer_view_data(*ctx.model, image->bufferView, where);
    }
  } catch (const LoadFailure& failure) {
    ctx.refuse(failure.reason);
    return false;
  }
  if (size <= 0 || !is_png_or_jpeg(bytes, size)) {
    ctx.refuse(where + ": is neither a PNG nor a JPEG image");
    return false;
  }
  int width = 0;
  int height = 0;
  int channels = 0;
  if (stbi_info_from_memory(bytes, size, &width, &height, &channels) == 0) {
    ctx.refuse(where + ": cannot be decoded: " + stbi_failure_reason());
    return false;
  }
  const std::string dimensions = std::to_string(width) + "x" + std::to_string(height) + " pixels";
  const int max_side = ctx.limits.texture_side;
  if (width <= 0 || height <= 0 || width > max_side || height > max_side) {
    ctx.refuse(where + ": " + dimensions + ", more than " + std::to_string(max_side) + " per side");
    return false;
  }
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (pixels > ctx.limits.texture_pixels - ctx.texture_pixels) {
    ctx.refuse(where + ": " + dimensions + " would take the asset's textures past " +
               std::to_string(ctx.limits.texture_pixels) + " pixels");
    return false;
  }
  ctx.texture_pixels += pixels;
  if (!tinygltf::LoadImageData(image, index, err, warn, required_width, required_height, bytes,
                               size, nullptr)) {
    return false;
  }
  if (image->width != width || image->height != height) {
    ctx.refuse(where + ": decoded as " + std::to_string(image->width) + "x" +
               std::to_string(image->height) + ", its header says " + dimensions);
    return false;
  }
  return true;
}

Result<Asset> load(std::span<const uint8_t> bytes, const std::filesystem::path& base_dir,
                   const std::string& shown_name, size_t bytes_already_read,
                   const AssetLimits& limits) {
  try {
    if (bytes.size() > limits.read_bytes) {
      fail("is larger than the " + size_text(limits.read_bytes) + " an asset may read");
    }
    std::span<const uint8_t> json_text = bytes;
    if (is_glb(bytes)) {
      check_glb_container(bytes);
      json_text = bytes.subspan(kGlbHeaderBytes + kChunkHeaderBytes,
                                read_u32_le(bytes.data() + kGlbHeaderBytes));
    } else if (bytes.empty()) {
      fail("empty file");
    }
    if (json_text.size() > limits.json_bytes) {
      fail("its JSON is larger than the " + size_text(limits.json_bytes) + " a glTF's JSON may be");
    }

    LoadContext ctx;
    ctx.limits = limits;
    ctx.asset_folder = base_dir.empty() ? std::filesystem::path(".") : base_dir;
    const std::string base = base_dir.string();
    ctx.uri_prefix = base.empty() ? "" : base.back() == '/' ? base : base + "/";
    ctx.bytes_read = bytes_already_read;
    check_spec(parse_bounded_json(json_text, limits.json_depth), ctx.uri_fields);

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(
        {&file_exists, &expand_file_path, &read_whole_file, &write_whole_file, &ctx});
    loader.SetImageLoader(&load_image, &ctx);
    tinygltf::Model model;
    ctx.model = &model;
    std::string err, warn;
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("file is too large");
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok =
        is_glb(bytes)
            ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, base)
            : loader.LoadASCIIFromString(&model, &err, &warn,
                                         reinterpret_cast<const char*>(bytes.data()), size, base);
    // A refused file is only a warning to tinygltf when it is an image; it is an error here.
    if (ctx.failure) fail(*ctx.failure);
    if (!ok) fail(one_line(err.empty() ? "tinygltf could not parse it" : err));
    return convert(model, limits);
  } catch (const LoadFailure& failure) {
    return Error{shown_name, "", failure.reason};
  } catch (const std::exception& e) {
    // tinygltf's JSON parser or an allocation for an absurd declared size.
    return Error{shown_name, "", std::string("could not parse: ") + e.what()};
  }
}

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

std::string format_vec(const float* v, int n) {
  std::string out = "(";
  for (int k = 0; k < n; ++k) {
    if (k > 0) out += ", ";
    out += format_number(v[k]);
  }
  return out + ")";
}

}  // namespace

size_t Asset::triangle_count() const {
  size_t n = 0;
  for (const MeshPart& part : parts)
    n += part.indices.size() / 3;
  return n;
}

size_t Asset::vertex_count() const {
  size_t n = 0;
  for (const MeshPart& part : parts)
    n += part.positions_m.size();
  return n;
}

Result<Asset> load_gltf_asset(const std::filesystem::path& path, const std::filesystem::path& root,
                              const AssetLimits& limits) {
  namespace fs = std::filesystem;
  const std::string shown = path.string();
  fs::path folder;
  std::vector<std::string> names;
  if (root.empty()) {
    const std::string name = path.filename().string();
    if (name.empty() || name == "." || name == "..") {
      // "levels/" or "..": a folder, whatever it holds.
      struct stat st {};
      if (::stat(path.c_str(), &st) != 0) return Error{shown, "", "no such file"};
      return Error{shown, "", not_a_file(st.st_mode)};
    }
    folder = path.parent_path();
    names = {name};
  } else {
    std::error_code ec;
    const fs::path relative = fs::absolute(path, ec).lexically_normal().lexically_relative(
        fs::absolute(root, ec).lexically_normal());
    const std::string text = relative.generic_string();
    if (ec || relative.empty() || text == "." || split_relative(text, false, names).has_value()) {
      return Error{shown, "", "lies outside " + in_quotes(root.string())};
    }
    folder = root;
  }
  std::vector<uint8_t> bytes;
  if (const auto refusal = read_below(
          folder, names, limits.read_bytes,
          "is larger than the " + size_text(limits.read_bytes) + " an asset may read", bytes)) {
    return Error{shown, "", *refusal};
  }
  return load(bytes, path.parent_path(), shown, bytes.size(), limits);
}

Result<Asset> load_gltf_asset_from_memory(std::span<const uint8_t> bytes,
                                          const std::filesystem::path& base_dir,
                                          const std::string& shown_name,
                                          const AssetLimits& limits) {
  return load(bytes, base_dir, shown_name, 0, limits);
}

std::string summarize_asset(const Asset& asset) {
  std::string out = "triangles " + std::to_string(asset.triangle_count()) + ", vertices " +
                    std::to_string(asset.vertex_count()) + ", parts " +
                    std::to_string(asset.parts.size()) + ", bounds " +
                    format_vec(&asset.bounds_min_m.x, 3) + " .. " +
                    format_vec(&asset.bounds_max_m.x, 3) + " m, materials " +
                    std::to_string(asset.materials.size());
  for (size_t m = 0; m < asset.materials.size(); ++m) {
    const Material& mat = asset.materials[m];
    out += m == 0 ? ": " : "; ";
    out += mat.name.empty() ? "#" + std::to_string(m) : "\"" + mat.name + "\"";
    out += " base colour " + format_vec(&mat.base_color_factor.x, 4);
    if (mat.base_color_texture >= 0) {
      const TextureImage& t = asset.textures[static_cast<size_t>(mat.base_color_texture)];
      out += " texture " + std::to_string(t.width) + "x" + std::to_string(t.height);
    }
  }
  return out;
}

}  // namespace tarn::assets
