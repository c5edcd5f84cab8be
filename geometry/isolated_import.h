#pragma once
// Runs an importer in a child process, so that whatever a corrupt file does to it (spin,
// exhaust memory, assert and abort) is an error for that file rather than a hang or a dead
// studio. The child sends the triangles back through a pipe; the parent waits for them at
// most a given time, then kills the child.

#include <functional>
#include <string>

#include "geometry/mesh.h"

namespace geometry {

struct IsolationLimits {
  double seconds = 60.0;                         ///< wall-clock time the import may take
  unsigned long long memoryBytes = 4ull << 30;   ///< memory the child may take beyond its start
};

/// `import()` run in a forked child under `limits`. Returns its mesh, or throws
/// MeshImportError: the child's own MeshImportError (its message), or "`file`: ..." when it
/// took too long, ran out of memory or died by a signal.
TriangleMesh importIsolated(const std::function<TriangleMesh()>& import, const std::string& file, const IsolationLimits& limits);

}  // namespace geometry
