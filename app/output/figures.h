#pragma once
// From a scene's views to figures: which parts to draw, the extent box, the camera.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "geometry/figure.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/annotation.h"
#include "render/ray_tracer.h"

namespace app {

/// The scene's views, or one auto-framed "overview" when it has none.
std::vector<ViewSpec> viewsOf(const Scene& scene);

/// The view named `name`; throws SceneError listing the names when there is none.
ViewSpec findView(const Scene& scene, const std::string& name);

geometry::ExtentBox extentFor(const Scene& scene, const ViewSpec& view);
/// An animation frame: the stage moved by `stageMotion` (legs bent to follow), legs tinted
/// by `legHeat`, and the predicted twist axis drawn, without ghost stages.
struct FrameState {
  fact::Twist stageMotion;
  std::vector<double> legHeat;
  std::vector<std::optional<std::array<double, 3>>> chamberHeat;  ///< per constraint: chamber pressure / maximum
  double exaggeration = 1.0;
  std::vector<std::vector<fact::RodNode>> legShapes;  ///< large deflection: legs as solved
};

geometry::Figure figureFor(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const FrameState* frame = nullptr);
/// What figureFor draws, before it is drawn: for a command that adds to it (a workspace).
geometry::DrawOptions drawOptionsFor(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const FrameState* frame = nullptr);
/// The view's camera, or one that frames the extent box from the front-left and above.
render::Camera cameraFor(const Scene& scene, const ViewSpec& view);
/// The camera a view is drawn with: cameraFor's, moved along and across its line of sight
/// so that everything `figure` draws fits a width x height image with a margin and room
/// for the key (a view with `crop: true` keeps its camera as given).
/// With `orbit`, it fits every turn of a turntable about the rough camera's target.
render::Camera framedCamera(const Scene& scene, const ViewSpec& view, const geometry::Figure& figure, int width, int height, bool orbit = false);

/// One view drawn and labelled: ray-traced, or rasterized with OSMesa when `raster`.
/// `annotations` receives where its labels and key went.
render::Image renderFigure(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const render::RenderSettings& settings, bool raster,
                           const render::Progress& progress = {}, render::Annotations* annotations = nullptr);
/// The same for `figure`, already made from the view (figureFor), when it is wanted again.
/// With `drawAnnotations` false the labels and key are laid out (into `annotations`) but
/// not drawn, for a vector figure that sets them as text.
render::Image renderFigure(const Scene& scene, const ViewSpec& view, const geometry::Figure& figure, const render::RenderSettings& settings, bool raster,
                           const render::Progress& progress = {}, render::Annotations* annotations = nullptr, bool drawAnnotations = true);

/// Images on white in a grid of `columns` (0: all in one row), each with its caption
/// underneath (a figure panel).
render::Image panel(const std::vector<render::Image>& images, const std::vector<std::string>& captions, int columns = 0);

/// The one camera a panel's cells are drawn with: framing every view's drawing at once in a
/// width x height cell, with room for the largest of their keys.
render::Camera panelCamera(const Scene& scene, const std::vector<ViewSpec>& views, const std::vector<geometry::Figure>& figures, int width, int height);

/// The scene's panel `spec`: its views drawn with panelCamera at `settings`' size each,
/// labelled with their own keys, in a grid captioned (a), (b)... (its captions, else the
/// views' names).
render::Image renderPanel(const Scene& scene, const fact::Analysis& a, const Scene::PanelSpec& spec, const render::RenderSettings& settings, bool raster,
                          const render::Progress& progress = {});

}  // namespace app
