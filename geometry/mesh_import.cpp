#include "geometry/mesh_import.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "geometry/assimp_reader.h"
#include "geometry/file_access.h"
#include "geometry/isolated_import.h"
#include "geometry/mesh_file_checks.h"
#include "geometry/module.h"

namespace geometry {

MeshLimits meshLimits() {
  MeshLimits l;
  if (const char* mb = std::getenv("FACTSTUDIO_MESH_MAX_MB")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(mb, &end, 10);
    if (end != mb && *end == '\0' && v > 0 && v < (1ull << 40)) l.maxBytes = v << 20;
  }
  if (const char* s = std::getenv("FACTSTUDIO_MESH_TIMEOUT_S")) {
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end != s && *end == '\0' && v >= 0 && v < 1e6) l.seconds = v;
  }
  return l;
}

std::pair<std::string, std::string> splitMeshSpec(const std::string& spec) {
  const auto hash = spec.rfind('#');
  if (hash == std::string::npos) return {spec, ""};
  return {spec.substr(0, hash), spec.substr(hash + 1)};
}

namespace {

// The checks that come before assimp sees a file: it may be read (file_access.h), is within
// the size limit, and a PLY or glTF file holds together (mesh_file_checks.h). Returns what
// assimp may read for it.
MeshReadRules checkMeshFile(const std::string& file) {
  const MeshLimits limits = meshLimits();
  std::error_code ec;
  if (readAllowed(file) && !std::filesystem::exists(file, ec)) throw MeshImportError(file + ": no such mesh file");
  std::string real;
  try {
    real = checkedReadPath(file, "mesh file", limits.maxBytes);
  } catch (const ReadRefused& e) {
    const std::string why = e.what();
    throw MeshImportError(why + (why.find("over the limit") != std::string::npos ? " (FACTSTUDIO_MESH_MAX_MB raises it)" : ""));
  }
  const std::uintmax_t size = std::filesystem::file_size(real);
  checkPlyFile(file, size, limits.maxVertices);
  checkGltfFile(file, size);
  return {std::filesystem::path(real).parent_path().string(), limits.maxBytes, limits.maxVertices};
}

template <typename F>
F assimpEntry(const char* symbol) {
  try {
    return reinterpret_cast<F>(moduleSymbol("factstudio_assimp", symbol));
  } catch (const ModuleError& e) {
    throw MeshImportError(e.what());
  }
}

TriangleMesh importWith(ReadMesh read, const std::string& spec, double scale) {
  const auto [file, node] = splitMeshSpec(spec);
  const MeshReadRules rules = checkMeshFile(file);
  TriangleMesh mesh;
  read(file, node, scale, rules, mesh);
  return mesh;
}

}  // namespace

std::vector<std::string> meshNodeNames(const std::string& file) {
  const MeshReadRules rules = checkMeshFile(file);
  std::vector<std::string> names;
  assimpEntry<MeshNodeNames>(kMeshNodeNamesSymbol)(file, rules, names);
  return names;
}

TriangleMesh importMesh(const std::string& spec, double scale) {
  if (!(scale > 0.0)) throw MeshImportError(splitMeshSpec(spec).first + ": the mesh scale must be positive");
  const MeshLimits limits = meshLimits();
  const ReadMesh read = assimpEntry<ReadMesh>(kReadMeshSymbol);  // opened here: a child only calls it
  if (limits.seconds == 0.0) return importWith(read, spec, scale);
  // assimp cannot be interrupted: a file it spins on, or that makes it allocate without
  // end, is fenced by running it in a child process with a deadline and a memory cap.
  return importIsolated([&] { return importWith(read, spec, scale); }, splitMeshSpec(spec).first, {limits.seconds, limits.memoryBytes});
}

}  // namespace geometry
