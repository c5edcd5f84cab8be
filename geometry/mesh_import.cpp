#include "geometry/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "geometry/isolated_import.h"
#include "geometry/mesh_file_checks.h"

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

const aiScene* load(Assimp::Importer& importer, const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw MeshImportError(file + ": no such mesh file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw MeshImportError(file + ": cannot read the mesh (" + ec.message() + ")");
  if (size > meshLimits().maxBytes)
    throw MeshImportError(file + ": the mesh file is " + std::to_string(size >> 20) + " MiB, over the limit of " + std::to_string(meshLimits().maxBytes >> 20) +
                          " MiB (FACTSTUDIO_MESH_MAX_MB raises it)");
  checkPlyFile(file, size, meshLimits().maxVertices);
  checkGltfFile(file, size);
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

namespace {

TriangleMesh importInProcess(const std::string& spec, double scale) {
  const auto split = splitMeshSpec(spec);
  const std::string file = split.first, nodeName = split.second;  // named: the lambdas below use them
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

}  // namespace

TriangleMesh importMesh(const std::string& spec, double scale) {
  if (!(scale > 0.0)) throw MeshImportError(splitMeshSpec(spec).first + ": the mesh scale must be positive");
  const MeshLimits limits = meshLimits();
  if (limits.seconds == 0.0) return importInProcess(spec, scale);
  // assimp cannot be interrupted: a file it spins on, or that makes it allocate without
  // end, is fenced by running it in a child process with a deadline and a memory cap.
  return importIsolated([&] { return importInProcess(spec, scale); }, splitMeshSpec(spec).first, {limits.seconds, limits.memoryBytes});
}

}  // namespace geometry
