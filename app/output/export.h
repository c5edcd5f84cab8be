#pragma once
// The 3D figures of a scene as glTF (render/gltf.h): a view as it is drawn, or one of the
// scene's pressure animations, for Blender, three.js and the gallery's viewer.

#include <string>

#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "geometry/figure.h"

namespace app {

/// Writes the figure of `view` to `path` (.glb or .gltf).
void exportView(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const std::string& path);

/// Writes the animation `name` (an entry of `animations:`) to `path`: its view, the stage
/// moving frame by frame and the legs bending with it. Throws SceneError for an unknown name.
void exportAnimation(const Scene& scene, const fact::Analysis& a, const std::string& name, const std::string& path);

/// For a gallery page in `dir`: `figure` (of `view`) as `dir/file` (.glb) and, beside it,
/// `file`.js, the same bytes as a script that hands them to the page's 3D viewer (a page
/// opened from file:// cannot fetch files, but it may load scripts).
void exportViewForGallery(const Scene& scene, const ViewSpec& view, const geometry::Figure& figure, const std::string& dir, const std::string& file);

/// Copies the 3D viewer's script (share/factstudio/viewer.js, three.js bundled) into `dir` as
/// factstudio-viewer.js. False, with a warning on stderr naming where it was looked for,
/// when this installation has none: the gallery is then written without 3D views.
bool installViewer(const std::string& dir);

}  // namespace app
