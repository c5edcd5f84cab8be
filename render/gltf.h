#pragma once
// A figure as a glTF 2.0 scene (.glb or .gltf), to keep working on it in Blender or on a
// web page: every part a named node, grouped by family (mechanism, constraint lines,
// freedom space, actuation space, motions, measured points, labels), in metres, with the
// paper's colours as PBR materials (translucent planes blended). An animation moves the
// stage node rigidly and morphs (or, where a part's mesh changes its shape, swaps) the rest.

#include <string>
#include <vector>

#include "fact/rigid_transform.h"
#include "geometry/figure.h"
#include "render/camera.h"

namespace render {

/// Frames of an animation: each frame's figure, and the stage's pose in it (the motion of
/// its rest position), at `fps` frames per second.
struct FigureAnimation {
  std::string name;
  std::vector<geometry::Figure> frames;
  std::vector<fact::RigidTransform> stagePoses;
  double fps = 12.0;
};

/// The family a part belongs to, by its name ("mechanism", "constraint lines", ...): one
/// node of the glTF scene holds each family's parts, so a viewer can show or hide it.
std::string familyOf(const std::string& partName);

/// The glTF of `figure` (and, if given, its animation, whose first frame should be the
/// figure itself), as a .glb (binary) when `binary`, else a .gltf with its buffer inline.
/// glTF is y-up: the families hang from one root node, "robot", whose rotation turns the
/// scene's z-up frame to it, so Blender and other viewers stand the robot up while every
/// node below keeps the scene's coordinates. With `camera`, a camera node (under the root)
/// sees the figure as the view does.
std::string gltfBytes(const geometry::Figure& figure, const std::string& title, const FigureAnimation* animation, bool binary,
                      const Camera* camera = nullptr);

/// The root node's rotation (x, y, z, w): -90 deg about x, taking the scene's +z to glTF's +y.
inline constexpr double kGltfRootRotation[4] = {-0.70710678118654752, 0.0, 0.0, 0.70710678118654752};

/// `bytes` in base64 (RFC 4648), for a .gltf's data URI and the gallery's model scripts.
std::string base64(const std::string& bytes);

/// Writes gltfBytes() to `path`, choosing binary or JSON by its extension (.glb, .gltf),
/// whole or not at all. Throws ImageError for another extension or a failed write.
void writeGltf(const geometry::Figure& figure, const std::string& title, const FigureAnimation* animation, const std::string& path, const Camera* camera = nullptr);

}  // namespace render
