#include "geometry/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace geometry {

MeshLimits meshLimits() {
  MeshLimits l;
  if (const char* mb = std::getenv("FACTSTUDIO_MESH_MAX_MB")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(mb, &end, 10);
    if (end != mb && *end == '\0' && v > 0 && v < (1ull << 40)) l.maxBytes = v << 20;
  }
  return l;
}

std::pair<std::string, std::string> splitMeshSpec(const std::string& spec) {
  const auto hash = spec.rfind('#');
  if (hash == std::string::npos) return {spec, ""};
  return {spec.substr(0, hash), spec.substr(hash + 1)};
}

namespace {

// A PLY header declares its element counts; a file too short to hold them is truncated
// (assimp would read past its end). Binary bodies need at least a byte per property.
void checkPlyHeader(const std::string& file, std::uintmax_t size) {
  std::ifstream in(file, std::ios::binary);
  std::string line, format;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) return;  // not PLY: assimp decides
  unsigned long long needed = 0, count = 0;
  int properties = 0;
  const auto close = [&] { needed += count * static_cast<unsigned long long>(std::max(properties, 1)); };
  bool ended = false;
  while (std::getline(in, line)) {
    if (line.rfind("end_header", 0) == 0) {
      ended = true;
      break;
    }
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") words >> format;
    if (word == "element") {
      close();
      std::string name;
      words >> name >> count;
      properties = 0;
      if (!words) throw MeshImportError(file + ": cannot read the mesh (a PLY element line without a count: \"" + line.substr(0, 60) + "\")");
    }
    if (word == "property") ++properties;
  }
  close();
  // Without its end the header runs into the body, where assimp's reader once spun.
  if (!ended) throw MeshImportError(file + ": cannot read the mesh (the PLY header has no end_header line)");
  if (format.rfind("binary", 0) == 0 && needed > size)
    throw MeshImportError(file + ": cannot read the mesh (the PLY header declares more elements than the file holds: it is truncated)");
}

// glTF buffers declare their byteLength, which the importer allocates before reading: a
// few corrupt bytes could ask for gigabytes. A GLB's header and chunks must fit the file,
// and no buffer may be larger than the file and the files beside it could hold.
void checkGltf(const std::string& file, std::uintmax_t size) {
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
    if (u32(8) > size) throw MeshImportError(file + ": cannot read the mesh (the GLB header declares " + std::to_string(u32(8)) + " bytes, but the file has " + std::to_string(size) + ")");
    if (head.size() >= 20 && 20ull + u32(12) > size) throw MeshImportError(file + ": cannot read the mesh (the GLB's JSON chunk runs past the end of the file)");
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
      throw MeshImportError(file + ": cannot read the mesh (a glTF buffer declares " + std::to_string(static_cast<unsigned long long>(declared)) +
                            " bytes, more than its files hold)");
  }
}

const aiScene* load(Assimp::Importer& importer, const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw MeshImportError(file + ": no such mesh file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw MeshImportError(file + ": cannot read the mesh (" + ec.message() + ")");
  if (size > meshLimits().maxBytes)
    throw MeshImportError(file + ": the mesh file is " + std::to_string(size >> 20) + " MiB, over the limit of " + std::to_string(meshLimits().maxBytes >> 20) +
                          " MiB (FACTSTUDIO_MESH_MAX_MB raises it)");
  checkPlyHeader(file, size);
  checkGltf(file, size);
  // ValidateDataStructure rejects scenes whose indices or counts do not hold together. No
  // other post-processing: assimp's triangulation asserts (aborts the process) on faces a
  // broken file leaves inconsistent, so polygons are fanned into triangles here instead.
  const aiScene* scene = importer.ReadFile(file, aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw MeshImportError(file + ": cannot read the mesh (" + std::string(importer.GetErrorString()) + ")");
  return scene;
}

const aiNode* findNode(const aiNode* node, const std::string& name) {
  if (name == node->mName.C_Str()) return node;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (const aiNode* n = findNode(node->mChildren[i], name)) return n;
  return nullptr;
}

aiMatrix4x4 globalTransform(const aiNode* node) {
  aiMatrix4x4 m;
  for (const aiNode* n = node; n; n = n->mParent) m = n->mTransformation * m;
  return m;
}

}  // namespace

std::vector<std::string> meshNodeNames(const std::string& file) {
  Assimp::Importer importer;
  const aiScene* scene = load(importer, file);
  std::vector<std::string> names;
  const std::function<void(const aiNode*)> walk = [&](const aiNode* n) {
    if (n->mName.length > 0) names.emplace_back(n->mName.C_Str());
    for (unsigned i = 0; i < n->mNumChildren; ++i) walk(n->mChildren[i]);
  };
  walk(scene->mRootNode);
  return names;
}

TriangleMesh importMesh(const std::string& spec, double scale) {
  const auto split = splitMeshSpec(spec);
  const std::string file = split.first, nodeName = split.second;  // named: the lambdas below use them
  if (!(scale > 0.0)) throw MeshImportError(file + ": the mesh scale must be positive");
  Assimp::Importer importer;
  const aiScene* scene = load(importer, file);
  const aiNode* root = scene->mRootNode;
  if (!nodeName.empty()) {
    root = findNode(scene->mRootNode, nodeName);
    if (!root) {
      std::string names;
      for (const std::string& n : meshNodeNames(file)) names += (names.empty() ? "" : ", ") + n;
      throw MeshImportError(file + ": no node named '" + nodeName + "' (the file has: " + names + ")");
    }
  }
  TriangleMesh out;
  const std::function<void(const aiNode*, const aiMatrix4x4&)> walk = [&](const aiNode* n, const aiMatrix4x4& parent) {
    const aiMatrix4x4 m = parent * n->mTransformation;
    for (unsigned k = 0; k < n->mNumMeshes; ++k) {
      const aiMesh* mesh = scene->mMeshes[n->mMeshes[k]];
      if (!(mesh->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON))) continue;
      const auto base = static_cast<std::uint32_t>(out.positions.size());
      if (out.positions.size() + mesh->mNumVertices > meshLimits().maxVertices)
        throw MeshImportError(file + ": the mesh has more than " + std::to_string(meshLimits().maxVertices) + " vertices, over the limit");
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D p = m * mesh->mVertices[v];
        const Eigen::Vector3f q(float(p.x * scale), float(p.y * scale), float(p.z * scale));
        if (!q.allFinite()) throw MeshImportError(file + ": vertex " + std::to_string(v + 1) + " is not a finite point");
        out.positions.push_back(q);
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices < 3 || !face.mIndices) continue;  // points and lines draw nothing
        for (unsigned c = 0; c < face.mNumIndices; ++c)
          if (face.mIndices[c] >= mesh->mNumVertices)
            throw MeshImportError(file + ": face " + std::to_string(f + 1) + " names vertex " + std::to_string(face.mIndices[c]) + " of " + std::to_string(mesh->mNumVertices));
        // A fan from the first corner (the faces of CAD exports are convex).
        for (unsigned c = 1; c + 1 < face.mNumIndices; ++c)
          out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[c], base + face.mIndices[c + 1]});
      }
    }
    for (unsigned i = 0; i < n->mNumChildren; ++i) walk(n->mChildren[i], m);
  };
  walk(root, root->mParent ? globalTransform(root->mParent) : aiMatrix4x4());
  if (out.triangles.empty()) throw MeshImportError(spec + ": the mesh has no triangles");
  return out;
}

}  // namespace geometry
