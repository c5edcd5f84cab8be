#pragma once
// What the assimp module (libfactstudio_assimp.so, geometry/assimp_reader.cpp) provides to
// mesh_import.cpp. Internal to geometry/.

#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/mesh_import.h"

namespace geometry {

/// What assimp may read for one mesh file: the files it names (a glTF's buffers, an OBJ's
/// .mtl) only inside `root` (the real folder of the mesh file), regular files only, each of
/// at most `maxBytes`; and at most `maxVertices` vertices in all.
struct MeshReadRules {
  std::string root;
  unsigned long long maxBytes = 0, maxVertices = 0;
};

/// The triangles of `file` (of its node `node` when not empty), node transforms applied,
/// scaled, into `out`; MeshImportError naming the file otherwise.
using ReadMesh = void (*)(const std::string& file, const std::string& node, double scale, const MeshReadRules& rules, TriangleMesh& out);
inline constexpr const char* kReadMeshSymbol = "factstudio_assimp_read_mesh";

/// The node names of `file`, into `out`.
using MeshNodeNames = void (*)(const std::string& file, const MeshReadRules& rules, std::vector<std::string>& out);
inline constexpr const char* kMeshNodeNamesSymbol = "factstudio_assimp_node_names";

}  // namespace geometry
