#include "render/gltf.h"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cstring>
#include <map>
#include <set>

#include "render/output_file.h"
#include "render/png.h"

namespace render {

using Json = nlohmann::ordered_json;
using geometry::Part;
using geometry::Point3;

std::string familyOf(const std::string& name) {
  const auto has = [&](const char* piece) { return name.find(piece) != std::string::npos; };
  const auto starts = [&](const char* piece) { return name.rfind(piece, 0) == 0; };
  if (starts("PFS ")) return "freedom space";
  if (starts("AFS ")) return "actuation space";
  if (has("constraint line") || has("constraint space line")) return "constraint lines";
  if (starts("marker ")) return "measured points";
  if (has(" axis") || has(" moved stage") || has(" solved shape")) return "motions";
  return "mechanism";
}

namespace {

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The binary buffer and the JSON arrays that describe it.
class Builder {
 public:
  Json accessors = Json::array(), bufferViews = Json::array();
  std::string bin;

  int floats(const std::vector<float>& values, const char* type, int components, int target, bool bounds) {
    const int view = addView(values.data(), values.size() * sizeof(float), target);
    Json a = {{"bufferView", view}, {"componentType", kFloat}, {"count", values.size() / static_cast<std::size_t>(components)}, {"type", type}};
    if (bounds) {
      std::vector<float> lo(static_cast<std::size_t>(components), INFINITY), hi(static_cast<std::size_t>(components), -INFINITY);
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(components);
        lo[c] = std::min(lo[c], values[i]), hi[c] = std::max(hi[c], values[i]);
      }
      a["min"] = lo, a["max"] = hi;
    }
    accessors.push_back(a);
    return static_cast<int>(accessors.size()) - 1;
  }
  int indices(const std::vector<std::array<std::uint32_t, 3>>& triangles, std::uint32_t vertices) {
    std::vector<std::uint32_t> flat;
    for (const auto& t : triangles) flat.insert(flat.end(), t.begin(), t.end());
    const int view = addView(flat.data(), flat.size() * sizeof(std::uint32_t), kElementArrayBuffer);
    accessors.push_back({{"bufferView", view}, {"componentType", kUnsignedInt}, {"count", flat.size()}, {"type", "SCALAR"},
                         {"min", {0}}, {"max", {vertices ? vertices - 1 : 0}}});
    return static_cast<int>(accessors.size()) - 1;
  }

 private:
  int addView(const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back('\0');
    Json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    bin.append(static_cast<const char*>(data), bytes);
    bufferViews.push_back(v);
    return static_cast<int>(bufferViews.size()) - 1;
  }
};

Eigen::Vector3d centroid(const geometry::TriangleMesh& m) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Point3& p : m.positions) c += p.cast<double>();
  return m.positions.empty() ? c : Eigen::Vector3d(c / static_cast<double>(m.positions.size()));
}

std::vector<float> relative(const geometry::TriangleMesh& m, const Eigen::Vector3d& origin) {
  std::vector<float> out;
  out.reserve(3 * m.positions.size());
  for (const Point3& p : m.positions) {
    const Eigen::Vector3d q = p.cast<double>() - origin;
    out.insert(out.end(), {float(q.x()), float(q.y()), float(q.z())});
  }
  return out;
}

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// Part names made unique in order of appearance ("PFS rotation line", "... 2", ...), so the
// same part has the same name in every frame of an animation.
std::vector<std::string> uniqueNames(const geometry::Figure& f) {
  std::map<std::string, int> seen;
  std::vector<std::string> names;
  for (const Part& p : f.parts) {
    const int n = ++seen[p.name];
    names.push_back(n == 1 ? p.name : p.name + " " + std::to_string(n));
  }
  return names;
}

bool sameShape(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  return a.positions.size() == b.positions.size() && a.triangles == b.triangles;
}

bool samePositions(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  return sameShape(a, b) && std::equal(a.positions.begin(), a.positions.end(), b.positions.begin());
}

// A material is named for what its colour means in the paper's drawings, else for the
// first part that wears it.
std::string materialName(const Part& p) {
  namespace st = geometry::style;
  const std::pair<geometry::Appearance, const char*> roles[] = {
      {st::kRotation, "rotation (red)"}, {st::kTranslation, "translation (black)"}, {st::kScrew, "screw (green)"},
      {st::kScrewStripe, "screw stripe"}, {st::kConstraint, "constraint line (blue)"}, {st::kAfsPlane, "AFS plane (translucent red)"},
      {st::kStage, "stage"}, {st::kGround, "ground"}, {st::kWire, "wire"}, {st::kTca, "TCA silicone"}, {st::kOutline, "outline"}};
  for (const auto& [look, name] : roles)
    if (look.r == p.look.r && look.g == p.look.g && look.b == p.look.b && look.opacity == p.look.opacity) return name;
  return p.name;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = static_cast<unsigned char>(bytes[i]), b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0u,
                        b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0u;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

std::string gltfBytes(const geometry::Figure& figure, const std::string& title, const FigureAnimation* animation, bool binary, const Camera* camera) {
  Builder b;
  Json materials = Json::array(), meshes = Json::array(), nodes = Json::array();
  std::map<std::array<float, 4>, int> materialOf;
  const auto material = [&](const Part& p) {
    const std::array<float, 4> key{p.look.r, p.look.g, p.look.b, p.look.opacity};
    if (const auto it = materialOf.find(key); it != materialOf.end()) return it->second;
    // The figure's colours are linear RGB, as glTF's base colour is. Matte and not metal,
    // as the ray tracer draws them; translucent ones blend and show both faces.
    Json m = {{"name", materialName(p)},
              {"pbrMetallicRoughness", {{"baseColorFactor", {p.look.r, p.look.g, p.look.b, p.look.opacity}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.7}}}};
    if (p.look.opacity < 1.0f) m["alphaMode"] = "BLEND", m["doubleSided"] = true;
    materials.push_back(m);
    return materialOf[key] = static_cast<int>(materials.size()) - 1;
  };
  const auto addMesh = [&](const std::string& name, const geometry::TriangleMesh& mesh, const Eigen::Vector3d& origin, const Part& look) {
    const int pos = b.floats(relative(mesh, origin), "VEC3", 3, kArrayBuffer, true);
    const int idx = b.indices(mesh.triangles, static_cast<std::uint32_t>(mesh.positions.size()));
    meshes.push_back({{"name", name}, {"primitives", {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"material", material(look)}, {"mode", 4}}}}});
    return static_cast<int>(meshes.size()) - 1;
  };
  std::map<std::string, std::vector<int>> family;  // family -> its part nodes
  std::vector<std::string> familyOrder;
  const auto addNode = [&](const std::string& fam, Json node) {
    nodes.push_back(std::move(node));
    if (!family.count(fam)) familyOrder.push_back(fam);
    family[fam].push_back(static_cast<int>(nodes.size()) - 1);
    return static_cast<int>(nodes.size()) - 1;
  };

  const std::vector<std::string> names = uniqueNames(figure);
  const bool animated = animation && animation->frames.size() > 1;
  std::vector<std::map<std::string, const Part*>> byName;  // per frame: part by unique name
  if (animated)
    for (const geometry::Figure& f : animation->frames) {
      const std::vector<std::string> n = uniqueNames(f);
      std::map<std::string, const Part*> m;
      for (std::size_t k = 0; k < f.parts.size(); ++k) m[n[k]] = &f.parts[k];
      byName.push_back(std::move(m));
    }
  const std::size_t frames = animated ? animation->frames.size() : 1;
  Json channels = Json::array(), samplers = Json::array();
  int timeAccessor = -1;
  std::vector<float> times;
  if (animated) {
    for (std::size_t k = 0; k < frames; ++k) times.push_back(static_cast<float>(double(k) / animation->fps));
    timeAccessor = b.floats(times, "SCALAR", 1, 0, true);
  }
  const auto channel = [&](int node, const char* path, const std::vector<float>& values, const char* type, int components, const char* interpolation) {
    samplers.push_back({{"input", timeAccessor}, {"output", b.floats(values, type, components, 0, false)}, {"interpolation", interpolation}});
    channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  };

  std::set<std::string> placed;
  for (std::size_t k = 0; k < figure.parts.size(); ++k) {
    const Part& p = figure.parts[k];
    const std::string& name = names[k];
    const Eigen::Vector3d c = centroid(p.mesh);
    // In every frame, and how it changes: not at all, rigidly (the stage), or in shape.
    bool everywhere = animated, still = true, oneShape = true;
    for (std::size_t f = 1; animated && f < frames; ++f) {
      const auto it = byName[f].find(name);
      if (it == byName[f].end()) {
        everywhere = false;
        continue;
      }
      still = still && samePositions(it->second->mesh, p.mesh);
      oneShape = oneShape && sameShape(it->second->mesh, p.mesh);
    }
    if (animated && (!everywhere || !oneShape)) continue;  // swapped frame by frame, below
    placed.insert(name);
    Json node = {{"name", name}, {"mesh", addMesh(name, p.mesh, c, p)}, {"translation", vec(c)}};
    if (!animated || still) {
      addNode(familyOf(p.name), node);
      continue;
    }
    if (p.name == "stage" && animation->stagePoses.size() == frames) {
      // The stage moves rigidly: its node carries each frame's pose relative to the first.
      const fact::RigidTransform first = animation->stagePoses.front();
      const fact::RigidTransform undo(first.rotation().transpose(), -(first.rotation().transpose() * first.translation()));
      std::vector<float> t, r;
      for (std::size_t f = 0; f < frames; ++f) {
        const fact::RigidTransform& X = animation->stagePoses[f];
        const fact::RigidTransform Y(X.rotation() * undo.rotation(), X.rotation() * undo.translation() + X.translation());
        const Eigen::Vector3d at = Y.applyToPoint(c);
        const Eigen::Quaterniond q(Y.rotation());
        t.insert(t.end(), {float(at.x()), float(at.y()), float(at.z())});
        r.insert(r.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
      }
      const int n = addNode(familyOf(p.name), node);
      channel(n, "translation", t, "VEC3", 3, "LINEAR");
      channel(n, "rotation", r, "VEC4", 4, "LINEAR");
      continue;
    }
    // A bending leg and the like: one morph target per later frame, weighted in turn.
    Json targets = Json::array();
    for (std::size_t f = 1; f < frames; ++f) {
      const geometry::TriangleMesh& m = byName[f].at(name)->mesh;
      std::vector<float> d;
      for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const Eigen::Vector3f delta = m.positions[v] - p.mesh.positions[v];
        d.insert(d.end(), {delta.x(), delta.y(), delta.z()});
      }
      targets.push_back({{"POSITION", b.floats(d, "VEC3", 3, kArrayBuffer, true)}});
    }
    Json& mesh = meshes[static_cast<std::size_t>(node["mesh"].get<int>())];
    mesh["primitives"][0]["targets"] = targets;
    mesh["weights"] = std::vector<float>(frames - 1, 0.0f);
    std::vector<float> w(frames * (frames - 1), 0.0f);
    for (std::size_t f = 1; f < frames; ++f) w[f * (frames - 1) + (f - 1)] = 1.0f;
    const int n = addNode(familyOf(p.name), node);
    channel(n, "weights", w, "SCALAR", 1, "LINEAR");
  }
  // Parts that come and go, or change their mesh: a node per frame, shown in its frame only.
  for (std::size_t f = 0; animated && f < frames; ++f) {
    const std::vector<std::string> n = uniqueNames(animation->frames[f]);
    for (std::size_t k = 0; k < animation->frames[f].parts.size(); ++k) {
      const Part& p = animation->frames[f].parts[k];
      if (placed.count(n[k])) continue;  // one node for every frame, placed above
      const Eigen::Vector3d c = centroid(p.mesh);
      const std::string name = n[k] + " (frame " + std::to_string(f + 1) + ")";
      Json node = {{"name", name}, {"mesh", addMesh(name, p.mesh, c, p)}, {"translation", vec(c)}};
      if (f != 0) node["scale"] = {0.0, 0.0, 0.0};
      const int id = addNode(familyOf(p.name), node);
      std::vector<float> s;
      for (std::size_t g = 0; g < frames; ++g) {
        const float on = g == f ? 1.0f : 0.0f;
        s.insert(s.end(), {on, on, on});
      }
      channel(id, "scale", s, "VEC3", 3, "STEP");
    }
  }
  for (const geometry::Label& l : figure.labels)
    addNode("labels", {{"name", l.text}, {"translation", vec(l.anchor)}, {"extras", {{"label", l.text}, {"color", {l.look.r, l.look.g, l.look.b}}}}});

  Json families = Json::array();
  for (const std::string& fam : familyOrder) {
    nodes.push_back({{"name", fam}, {"children", family[fam]}});
    families.push_back(nodes.size() - 1);
  }
  Json cameras = Json::array();
  if (camera) {
    // glTF's camera looks along its node's -z with +y up: the node's axes are the view's
    // right, up and back, in the scene's frame (the root turns them with everything else).
    const Eigen::Vector3d back = (camera->eye - camera->target).normalized();
    Eigen::Vector3d right = camera->up.cross(back);
    right = right.norm() > 1e-9 ? right.normalized() : back.unitOrthogonal();  // an up along the view: any roll
    const Eigen::Vector3d up = back.cross(right);
    Eigen::Matrix3d axes;
    axes << right, up, back;
    const Eigen::Quaterniond q(axes);
    const double distance = (camera->eye - camera->target).norm();
    Json cam = {{"name", "view"}};
    if (camera->orthographic())
      cam.update({{"type", "orthographic"},
                  {"orthographic", {{"xmag", 0.5 * camera->orthoHeight}, {"ymag", 0.5 * camera->orthoHeight}, {"znear", distance / 1000}, {"zfar", distance * 100}}}});
    else
      cam.update({{"type", "perspective"}, {"perspective", {{"yfov", camera->fovDegrees * M_PI / 180.0}, {"znear", distance / 1000}, {"zfar", distance * 100}}}});
    cameras.push_back(cam);
    nodes.push_back({{"name", "view camera"}, {"camera", 0}, {"translation", vec(camera->eye)}, {"rotation", {q.x(), q.y(), q.z(), q.w()}}});
    families.push_back(nodes.size() - 1);
  }
  // glTF is y-up (its specification, section 3.4): one root turns the scene's z up to +y.
  nodes.push_back({{"name", "robot"}, {"children", families},
                   {"rotation", {kGltfRootRotation[0], kGltfRootRotation[1], kGltfRootRotation[2], kGltfRootRotation[3]}}});
  const Json root = Json::array({nodes.size() - 1});
  Json legend = Json::array();
  for (const geometry::LegendEntry& e : figure.legend) legend.push_back({{"text", e.text}, {"color", {e.look.r, e.look.g, e.look.b, e.look.opacity}}, {"mark", e.mark}});
  Json doc = {{"asset", {{"version", "2.0"}, {"generator", "FACT Studio"}}}, {"scene", 0},
              {"scenes", {{{"name", title}, {"nodes", root}, {"extras", {{"legend", legend}, {"families", familyOrder}}}}}}, {"nodes", nodes},
              {"meshes", meshes}, {"materials", materials}, {"accessors", b.accessors}, {"bufferViews", b.bufferViews}};
  if (animated) doc["animations"] = {{{"name", animation->name}, {"channels", channels}, {"samplers", samplers}}};
  if (!cameras.empty()) doc["cameras"] = cameras;
  while (b.bin.size() % 4) b.bin.push_back('\0');
  if (!binary) {
    doc["buffers"] = {{{"byteLength", b.bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(b.bin)}}};
    return doc.dump(1) + "\n";
  }
  doc["buffers"] = {{{"byteLength", b.bin.size()}}};
  std::string json = doc.dump();
  while (json.size() % 4) json.push_back(' ');
  std::string out;
  const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };  // glTF is little-endian, as x86 is
  u32(0x46546C67u);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + b.bin.size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534Au);  // "JSON"
  out += json;
  u32(static_cast<std::uint32_t>(b.bin.size()));
  u32(0x004E4942u);  // "BIN"
  out += b.bin;
  return out;
}

void writeGltf(const geometry::Figure& figure, const std::string& title, const FigureAnimation* animation, const std::string& path, const Camera* camera) {
  const auto ends = [&](const std::string& e) { return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0; };
  if (!ends(".glb") && !ends(".gltf")) throw ImageError(path + ": a glTF file ends in .glb (binary) or .gltf (JSON)");
  writeFileAtomically(path, gltfBytes(figure, title, animation, ends(".glb"), camera));
}

}  // namespace render
