// The assimp module (libfactstudio_assimp.so): what mesh_import.cpp asks of assimp, in a
// shared object opened at the first import so that scenes without meshes never load assimp
// and the libraries it brings. The file has passed mesh_import.cpp's checks already.
#include "geometry/assimp_reader.h"

#include <assimp/BaseImporter.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/importerdesc.h>
#include <sys/stat.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <functional>
#include <vector>
#include <sstream>

namespace geometry {

namespace {

// assimp opens the files a mesh names (glTF buffers and images, an OBJ's .mtl) through its
// IOSystem: this one opens only regular files inside the mesh file's own folder tree, links
// resolved, within the size cap, and only for reading. A refused file "does not exist" to
// assimp, whether it exists or not.
class ConfinedIo : public Assimp::DefaultIOSystem {
 public:
  explicit ConfinedIo(const MeshReadRules& rules) : rules_(rules) {}

  bool Exists(const char* file) const override { return allowed(file) && Assimp::DefaultIOSystem::Exists(file); }

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strpbrk(mode, "wa+") || !allowed(file)) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }

  mutable std::string refusal;  ///< the first file refused, for the error

 private:
  bool allowed(const char* file) const {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(file, ec), ec);
    const fs::path rel = ec ? fs::path() : p.lexically_relative(rules_.root);
    struct stat st {};
    if (rel.empty() || *rel.begin() == ".." || ::stat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || static_cast<unsigned long long>(st.st_size) > rules_.maxBytes) {
      if (refusal.empty() && !ec && !(rel.empty() || *rel.begin() == ".."))
        refusal = std::string(file) + " is not a regular file within the size limit";
      else if (refusal.empty())
        refusal = std::string(file) + " lies outside the mesh's folder " + rules_.root;
      return false;
    }
    return true;
  }

  MeshReadRules rules_;
};

// assimp picks a reader by what a file holds, and when the reader of its extension declines
// it tries every other one of its sixty: a ".gltf" file beginning with "ply" reached the PLY
// reader that way and spun there (the fuzzer's inputs are kept in
// tests/fuzz/regressions/mesh/). Only the readers of the file's own extension stay, so a
// file is read as what its name says or not at all, and the checks made before assimp
// (mesh_file_checks.h) are the checks of the reader that runs.
void keepReadersOf(Assimp::Importer& importer, const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<Assimp::BaseImporter*> others;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* desc = importer.GetImporterInfo(i);
    std::istringstream names(desc && desc->mFileExtensions ? desc->mFileExtensions : "");
    bool own = false;
    for (std::string name; names >> name;) own = own || name == ext;
    if (!own) others.push_back(importer.GetImporter(i));
  }
  if (others.size() == importer.GetImporterCount())
    throw MeshImportError(file + ": cannot read the mesh (assimp reads a mesh by its extension: .stl, .obj, .ply, .gltf, .glb and others; " +
                          (ext.empty() ? std::string("this name has none)") : "it has no reader for ." + ext + ")"));
  for (Assimp::BaseImporter* reader : others)
    if (importer.UnregisterLoader(reader) == aiReturn_SUCCESS) delete reader;  // no longer the importer's to delete
}

const aiScene* load(Assimp::Importer& importer, const std::string& file, const MeshReadRules& rules) {
  keepReadersOf(importer, file);
  auto* io = new ConfinedIo(rules);
  importer.SetIOHandler(io);  // the importer owns it
  // ValidateDataStructure rejects scenes whose indices or counts do not hold together. No
  // other post-processing: assimp's triangulation asserts (aborts the process) on faces a
  // broken file leaves inconsistent, so polygons are fanned into triangles here instead.
  const aiScene* scene = importer.ReadFile(file, aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw MeshImportError(file + ": cannot read the mesh (" + (io->refusal.empty() ? std::string(importer.GetErrorString()) : io->refusal) + ")");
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

std::vector<std::string> nodeNames(const std::string& file, const MeshReadRules& rules) {
  Assimp::Importer importer;
  const aiScene* scene = load(importer, file, rules);
  std::vector<std::string> names;
  const std::function<void(const aiNode*)> walk = [&](const aiNode* n) {
    if (n->mName.length > 0) names.emplace_back(n->mName.C_Str());
    for (unsigned i = 0; i < n->mNumChildren; ++i) walk(n->mChildren[i]);
  };
  walk(scene->mRootNode);
  return names;
}

TriangleMesh readMesh(const std::string& file, const std::string& nodeName, double scale, const MeshReadRules& rules) {
  const unsigned long long maxVertices = rules.maxVertices;
  Assimp::Importer importer;
  const aiScene* scene = load(importer, file, rules);
  const aiNode* root = scene->mRootNode;
  if (!nodeName.empty()) {
    root = findNode(scene->mRootNode, nodeName);
    if (!root) {
      std::string names;
      for (const std::string& n : nodeNames(file, rules)) names += (names.empty() ? "" : ", ") + n;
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
      if (out.positions.size() + mesh->mNumVertices > maxVertices)
        throw MeshImportError(file + ": the mesh has more than " + std::to_string(maxVertices) + " vertices, over the limit");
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
  if (out.triangles.empty()) throw MeshImportError(file + (nodeName.empty() ? "" : "#" + nodeName) + ": the mesh has no triangles");
  return out;
}

}  // namespace

}  // namespace geometry

// The module's entry points (the only symbols it exports).
extern "C" __attribute__((visibility("default"))) void factstudio_assimp_read_mesh(const std::string& file, const std::string& node, double scale,
                                                                                   const geometry::MeshReadRules& rules, geometry::TriangleMesh& out) {
  out = geometry::readMesh(file, node, scale, rules);
}

extern "C" __attribute__((visibility("default"))) void factstudio_assimp_node_names(const std::string& file, const geometry::MeshReadRules& rules,
                                                                                    std::vector<std::string>& out) {
  out = geometry::nodeNames(file, rules);
}
