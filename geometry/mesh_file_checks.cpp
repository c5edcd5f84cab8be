#include "geometry/mesh_file_checks.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "geometry/mesh_import.h"

namespace geometry {

namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& why) { throw MeshImportError(file + ": cannot read the mesh (" + why + ")"); }

std::string showLine(const std::string& line) {
  std::string shown;
  for (char c : line.substr(0, 60)) shown += (c >= 0x20 && c < 0x7f) ? c : '?';
  return "\"" + shown + (line.size() > 60 ? "...\"" : "\"");
}

// The PLY scalar types and their sizes in a binary body.
int plyTypeSize(const std::string& type) {
  static const std::map<std::string, int> kSizes = {{"char", 1},  {"uchar", 1},  {"int8", 1},    {"uint8", 1},   {"short", 2},   {"ushort", 2},
                                                    {"int16", 2}, {"uint16", 2}, {"int", 4},     {"uint", 4},    {"int32", 4},   {"uint32", 4},
                                                    {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = kSizes.find(type);
  return it == kSizes.end() ? 0 : it->second;
}

bool isName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'; });
}

bool isIntegerType(const std::string& type) { return plyTypeSize(type) > 0 && type.find("float") == std::string::npos && type != "double"; }

bool isSignedType(const std::string& type) { return type == "char" || type == "short" || type == "int" || type.rfind("int", 0) == 0; }

struct PlyProperty {
  std::string name;
  int size = 0;  // a scalar's bytes, or a list item's
  int countSize = 0;  // a list's count bytes; 0 for a scalar
  bool countSigned = false;
};

struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyProperty> properties;
  unsigned long long minBinaryBytes = 0;  // per element: scalars, and each list's count
};

// The largest count a list's count type can hold.
unsigned long long maxCount(const PlyProperty& p) {
  const int bits = 8 * p.countSize - (p.countSigned ? 1 : 0);
  return bits >= 64 ? ~0ull : (1ull << bits) - 1;
}

// Walks the body the header describes, value by value, and refuses a list whose count its
// count type cannot hold or the rest of its line (ASCII) or file (binary) cannot hold. assimp's reader reserves a
// list's memory from its count before reading it: one ASCII face line that claimed a
// count of 10^40 made it ask for 11 GB (the fuzzer's input is kept in
// tests/fuzz/regressions/render/).
void checkPlyBody(const std::string& file, const std::string& body, const std::string& format, const std::vector<PlyElement>& elements) {
  std::size_t at = 0;
  const auto truncated = [&](const PlyElement& e, unsigned long long i) {
    refuse(file, "the PLY body ends inside " + e.name + " " + std::to_string(i) + " of " + std::to_string(e.count) + ": it is truncated");
  };
  const auto badList = [&](const PlyElement& e, unsigned long long i, const PlyProperty& p, const std::string& count, std::size_t room) {
    refuse(file, "the list '" + p.name + "' of " + e.name + " " + std::to_string(i) + " claims " + count + " values; its count type holds at most " +
                     std::to_string(maxCount(p)) + " and the rest of " + std::string(format == "ascii" ? "its line " : "the file ") + std::to_string(room));
  };
  if (format == "ascii") {
    // assimp reads an ASCII body a line per element: each element's values, a list's count
    // and its values included, must be on its own line.
    std::size_t line = 0;
    const auto nextLine = [&]() -> std::string_view {
      while (at < body.size()) {
        const std::size_t end = std::min(body.find('\n', at), body.size());
        const std::string_view l(body.data() + at, end - at);
        at = end + 1;
        ++line;
        if (l.find_first_not_of(" \t\r\f\v") != std::string_view::npos) return l;
      }
      return {};
    };
    for (const PlyElement& e : elements)
      for (unsigned long long i = 0; i < e.count; ++i) {
        const std::string_view l = nextLine();
        if (l.empty()) truncated(e, i);
        std::vector<std::string_view> tokens;
        for (std::size_t k = 0; k < l.size();) {
          while (k < l.size() && std::isspace(static_cast<unsigned char>(l[k]))) ++k;
          const std::size_t start = k;
          while (k < l.size() && !std::isspace(static_cast<unsigned char>(l[k]))) ++k;
          if (k > start) tokens.push_back(l.substr(start, k - start));
        }
        std::size_t t = 0;
        for (const PlyProperty& p : e.properties) {
          if (t >= tokens.size())
            refuse(file, "line " + std::to_string(line) + " of the PLY body holds too few values for " + e.name + " " + std::to_string(i) + " (its '" + p.name + "' is missing)");
          const std::string_view value = tokens[t++];
          if (p.countSize == 0) continue;
          const std::size_t room = tokens.size() - t;
          const bool digits = value.size() <= 20 && value.find_first_not_of("0123456789") == std::string_view::npos;
          const unsigned long long n = digits ? std::strtoull(std::string(value).c_str(), nullptr, 10) : 0;
          if (!digits || n > maxCount(p) || n > room) badList(e, i, p, showLine(std::string(value)), room);
          t += static_cast<std::size_t>(n);
        }
      }
    return;
  }
  const bool little = format == "binary_little_endian";
  for (const PlyElement& e : elements)
    for (unsigned long long i = 0; i < e.count; ++i)
      for (const PlyProperty& p : e.properties) {
        if (p.countSize == 0) {
          if (body.size() - at < static_cast<std::size_t>(p.size)) truncated(e, i);
          at += static_cast<std::size_t>(p.size);
          continue;
        }
        if (body.size() - at < static_cast<std::size_t>(p.countSize)) truncated(e, i);
        unsigned long long n = 0;
        for (int b = 0; b < p.countSize; ++b) {
          const auto byte = static_cast<unsigned char>(body[at + static_cast<std::size_t>(little ? p.countSize - 1 - b : b)]);
          n = (n << 8) | byte;
        }
        at += static_cast<std::size_t>(p.countSize);
        const bool negative = p.countSigned && (n >> (8 * p.countSize - 1)) != 0;
        const std::size_t room = (body.size() - at) / static_cast<std::size_t>(p.size);
        if (negative || n > room) badList(e, i, p, negative ? "a negative number of" : std::to_string(n), room);
        at += static_cast<std::size_t>(n) * static_cast<std::size_t>(p.size);
      }
}

}  // namespace

void checkPlyFile(const std::string& file, std::uintmax_t size, unsigned long long maxVertices) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);
  const bool byName = std::filesystem::path(file).extension() == ".ply";
  if (line.rfind("ply", 0) != 0 && !byName) return;  // not PLY: assimp decides
  // The header is read line by line, and everything in it must be PLY: assimp's reader has
  // spun on unknown types and garbled keywords, and silently read zeros for a vertex
  // coordinate whose property name was misspelt.
  const auto strip = [](std::string& s) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
  };
  strip(line);
  if (line != "ply") refuse(file, "a PLY file starts with the line \"ply\"; this one starts with " + showLine(line));
  std::string format;
  std::vector<PlyElement> elements;
  std::uintmax_t headerBytes = 4;
  bool ended = false;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    headerBytes += line.size() + 1;
    if (headerBytes > (1u << 20)) refuse(file, "the PLY header is over 1 MiB long");
    strip(line);
    const std::string where = "PLY header line " + std::to_string(lineNo) + " " + showLine(line);
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header") {
      ended = true;
      break;
    }
    if (word == "comment" || word == "obj_info") continue;
    std::vector<std::string> rest;
    for (std::string w; words >> w;) rest.push_back(w);
    if (word == "format") {
      if (rest.size() != 2 || (rest[0] != "ascii" && rest[0] != "binary_little_endian" && rest[0] != "binary_big_endian") || rest[1] != "1.0")
        refuse(file, where + ": the format is ascii, binary_little_endian or binary_big_endian, version 1.0");
      format = rest[0];
    } else if (word == "element") {
      if (format.empty()) refuse(file, where + ": the format line comes before the elements");
      char* end = nullptr;
      const unsigned long long count = rest.size() == 2 ? std::strtoull(rest[1].c_str(), &end, 10) : 0;
      if (rest.size() != 2 || !isName(rest[0]) || rest[1].find_first_not_of("0123456789") != std::string::npos || !end || *end != '\0' || count > (1ull << 32))
        refuse(file, where + ": an element is \"element NAME COUNT\"");
      elements.push_back({rest[0], count, {}, 0});
    } else if (word == "property") {
      if (elements.empty()) refuse(file, where + ": a property before any element");
      PlyElement& e = elements.back();
      if (rest.size() == 2 && plyTypeSize(rest[0]) > 0 && isName(rest[1])) {
        e.minBinaryBytes += static_cast<unsigned long long>(plyTypeSize(rest[0]));
        e.properties.push_back({rest[1], plyTypeSize(rest[0]), 0, false});
      } else if (rest.size() == 4 && rest[0] == "list" && isIntegerType(rest[1]) && plyTypeSize(rest[2]) > 0 && isName(rest[3])) {
        e.minBinaryBytes += static_cast<unsigned long long>(plyTypeSize(rest[1]));
        e.properties.push_back({rest[3], plyTypeSize(rest[2]), plyTypeSize(rest[1]), isSignedType(rest[1])});
      } else {
        refuse(file, where + ": a property is \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\", with TYPE one of char, uchar, short, ushort, int, uint, float, double (or int8 ... float64) and COUNT_TYPE an integer type");
      }
    } else {
      refuse(file, where + ": not a PLY header keyword (format, element, property, comment, obj_info, end_header)");
    }
  }
  // Without its end the header runs into the body, where assimp's reader once spun.
  if (!ended) refuse(file, "the PLY header has no end_header line");
  if (format.empty()) refuse(file, "the PLY header has no format line");
  const auto vertex = std::find_if(elements.begin(), elements.end(), [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == elements.end()) refuse(file, "the PLY header has no vertex element");
  for (const char* axis : {"x", "y", "z"})
    if (std::none_of(vertex->properties.begin(), vertex->properties.end(), [&](const PlyProperty& p) { return p.name == axis && p.countSize == 0; }))
      refuse(file, std::string("the PLY vertex element has no '") + axis + "' property");
  if (vertex->count > maxVertices)
    throw MeshImportError(file + ": the mesh has " + std::to_string(vertex->count) + " vertices, over the limit of " + std::to_string(maxVertices));
  // The least body the header promises: binary, every scalar and every list's count; ASCII,
  // a digit and a separator per value.
  const std::uintmax_t body = size > headerBytes ? size - headerBytes : 0;
  long double needed = 0;
  for (const PlyElement& e : elements)
    needed += static_cast<long double>(e.count) * (format == "ascii" ? 2.0L * static_cast<long double>(e.properties.size()) : static_cast<long double>(e.minBinaryBytes));
  if (format == "ascii" && needed > 0) needed -= 1;  // the last value needs no separator
  if (needed > static_cast<long double>(body)) refuse(file, "the PLY header declares more elements than the file holds: it is truncated");
  std::string text(static_cast<std::size_t>(body), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  checkPlyBody(file, text, format, elements);
}

// glTF buffers declare their byteLength, which the importer allocates before reading: a
// few corrupt bytes could ask for gigabytes. A GLB's header and chunks must fit the file,
// and no buffer may be larger than the file and the files beside it could hold.
void checkGltfFile(const std::string& file, std::uintmax_t size) {
  const std::string ext = std::filesystem::path(file).extension().string();
  if (ext != ".glb" && ext != ".gltf") return;
  std::ifstream in(file, std::ios::binary);
  std::string head(std::min<std::uintmax_t>(size, 1u << 20), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (ext == ".glb" && head.size() >= 12 && head.compare(0, 4, "glTF") == 0) {
    const auto u32 = [&](std::size_t at) {
      return at + 4 <= head.size() ? std::uint32_t(std::uint8_t(head[at])) | std::uint32_t(std::uint8_t(head[at + 1])) << 8 |
                                         std::uint32_t(std::uint8_t(head[at + 2])) << 16 | std::uint32_t(std::uint8_t(head[at + 3])) << 24
                                   : 0u;
    };
    if (u32(8) > size) refuse(file, "the GLB header declares " + std::to_string(u32(8)) + " bytes, but the file has " + std::to_string(size));
    if (head.size() >= 20 && 20ull + u32(12) > size) refuse(file, "the GLB's JSON chunk runs past the end of the file");
  }
  // The largest amount of data a buffer could really have: this file and its neighbours.
  std::uintmax_t available = size;
  std::error_code ec;
  const auto dir = std::filesystem::path(file).parent_path();
  for (std::filesystem::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) available += it->file_size(ec);
  for (std::size_t at = head.find("\"byteLength\""); at != std::string::npos; at = head.find("\"byteLength\"", at + 1)) {
    const std::size_t colon = head.find(':', at);
    if (colon == std::string::npos) break;
    const double declared = std::strtod(head.c_str() + colon + 1, nullptr);
    if (declared > static_cast<double>(available))
      refuse(file, "a glTF buffer declares " + std::to_string(static_cast<unsigned long long>(declared)) + " bytes, more than its files hold");
  }
}

}  // namespace geometry
