#pragma once
// Mesh import through assimp: STL (ASCII and binary), OBJ, PLY, glTF/GLB and the other
// formats assimp reads, with a unit scale and the choice of one named node of a
// multi-part file ("robot.glb#stage").

#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mesh.h"

namespace geometry {

class MeshImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a mesh file may hold, and take, before import refuses it: a mesh for a robot's
/// part, not a city. FACTSTUDIO_MESH_MAX_MB sets the byte limit and
/// FACTSTUDIO_MESH_TIMEOUT_S the time limit (0: import in this process, with no limit).
struct MeshLimits {
  unsigned long long maxBytes = 512ull << 20;
  unsigned long long maxVertices = 20'000'000;
  double seconds = 60.0;                        ///< wall-clock time for one file
  unsigned long long memoryBytes = 4ull << 30;  ///< memory the importer may take for it
};
MeshLimits meshLimits();

/// Splits "file#node" into the file and the node name (empty when there is no '#').
std::pair<std::string, std::string> splitMeshSpec(const std::string& spec);

/// Reads the triangles of `spec` ("file" or "file#node"), node transforms applied, every
/// coordinate multiplied by `scale` (e.g. 0.001 for a file in mm when the scene is in m).
/// Throws MeshImportError naming the file: missing, unreadable or corrupt, no such node
/// (with the names there are), no triangles, or over a limit of MeshLimits. The importer
/// runs in a child process (see isolated_import.h) unless the time limit is 0.
TriangleMesh importMesh(const std::string& spec, double scale = 1.0);

/// The names of the nodes in a file, for messages and `--list`.
std::vector<std::string> meshNodeNames(const std::string& file);

}  // namespace geometry
