#pragma once
// Checks of a mesh file made before assimp reads it. assimp trusts the counts and sizes a
// file declares: a few corrupt bytes can make it allocate gigabytes, read past the end, or
// spin. These checks read only what the file says about itself (a PLY header, a glTF's
// declared buffer lengths) and refuse what cannot hold together, naming the file and why.

#include <cstdint>
#include <string>

namespace geometry {

/// Throws MeshImportError when `file` (of `size` bytes) is a PLY file whose header does not
/// follow the PLY format (keywords, types, counts, the vertex coordinates x, y, z), or
/// declares more data than the file holds. Other files pass.
void checkPlyFile(const std::string& file, std::uintmax_t size, unsigned long long maxVertices);

/// Throws MeshImportError when `file` is a glTF or GLB file whose header or buffers declare
/// more bytes than it (and the files beside it) could hold. Other files pass.
void checkGltfFile(const std::string& file, std::uintmax_t size);

}  // namespace geometry
