#pragma once
// `factstudio watch`: the studio loop. The scene file and every mesh it names are polled;
// on each change the scene is analysed again and drawn again, cheapest first: a raster
// preview, then the ray-traced views, then the scene's animations. A change while drawing
// abandons the stale work. Output goes to a folder with an index.html that reloads itself
// when new output arrives (it polls status.js, which works from file://).
//
// A scene with an error never ends the loop: the error (file:line:col: field) goes to
// stderr and onto the page, and the last good images and tables stay. Images drawn from an
// earlier version of the scene are marked stale on the page until they are redrawn.
//
// May include: fact, geometry, render, app/scene, app/model, app/output

#include <atomic>
#include <string>
#include <vector>

#include "app/output/render_jobs.h"

namespace app {

struct WatchOptions {
  std::string scenePath;
  std::string outDir = "watch";
  RenderOptions render;                 ///< the ray-traced views (size empty: 640x480)
  std::string previewSize = "640x480";  ///< the raster preview
  bool rayTrace = true;                 ///< false: previews only
  bool animations = true;               ///< render the scene's `animations:`
  int pollMilliseconds = 100;
  /// A scene that fails to load is read again after this long before the error is shown:
  /// an editor that truncates the file and then writes it is caught half way.
  int settleMilliseconds = 300;
  ModelOverride model;                  ///< the command line's model, over the scene's
};

/// Runs until `stop` becomes true; returns the number of passes made. Throws only for an
/// output folder that cannot be written.
int watchScene(const WatchOptions& options, const std::atomic<bool>& stop);

/// Files the loop watches for a scene: the scene itself and the meshes it names.
std::vector<std::string> watchedFiles(const std::string& scenePath, const Scene* scene);

}  // namespace app
