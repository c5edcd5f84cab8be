#pragma once
// HTML pages of designs: the gallery `factstudio figures` writes beside its images, and the
// live page of `factstudio watch`. Self-contained: inline styles and scripts only, so a
// page works offline from file:// and can be published as a plain folder.

#include <string>
#include <vector>

#include "app/output/report.h"
#include "app/scene/scene.h"

namespace app {

struct GalleryItem {
  enum class Kind { Image, Animation, Plot };
  std::string file;     ///< relative to the page
  std::string title;    ///< e.g. the view name
  std::string caption;  ///< what it shows and what each colour means
  Kind kind = Kind::Image;
  std::vector<std::pair<std::string, std::string>> links = {};  ///< text, relative href (e.g. the plot's data)
  bool stale = false;  ///< drawn from an earlier version of the scene (watch), being redrawn
  std::string model = {};  ///< the figure as glTF (.glb, with its .glb.js beside it): shown in the 3D viewer
};

struct GallerySection {
  std::string id;  ///< anchor, from the scene file's name
  std::string title, description;
  std::vector<std::pair<std::string, std::string>> links;  ///< text, relative href (scene file, reports)
  Json analysis;                                           ///< analysisJson(); null: none yet
  std::vector<GalleryItem> items;
  std::string error;  ///< shown above everything (watch: the scene has an error)
  std::string note;   ///< a status line (watch: "rendering...")
};

struct PageOptions {
  std::string title = "FACT Studio gallery";
  std::string intro;
  /// Watch mode: the page polls `status.js` and reloads when its version differs.
  bool live = false;
  long version = 0;
  /// factstudio-viewer.js is beside the page: items with a model get a 3D view.
  bool viewer = false;
};

std::string htmlEscape(const std::string& text);

/// The sections that show an error: the scenes of a batch that failed, whole or in part.
std::size_t failedScenes(const std::vector<GallerySection>& sections);

/// A section as JSON and back, exactly: how a shard of `figures` hands its sections to
/// `merge`, which writes the page.
Json sectionJson(const GallerySection& section);
GallerySection sectionFromJson(const Json& j);

/// What a view shows and what each colour means, for its caption.
std::string viewCaption(const Scene& scene, const ViewSpec& view, const Json& analysis);

/// The analysis as tables in the paper's style: counts and FACT types; constraints; the
/// AFS twists per unit load (Eq. (13)); stage motions with Table 2's quantities and loads.
std::string analysisTablesHtml(const Json& analysis);

std::string pageHtml(const std::vector<GallerySection>& sections, const PageOptions& options);

/// The page `factstudio figures` writes for a batch: `scenesDrawn` scenes drawn with
/// `spp` samples per pixel, `failed` of them failed.
std::string figuresPageHtml(const std::vector<GallerySection>& sections, int scenesDrawn, std::size_t failed, int spp, bool viewer);

/// `text` written to `path` through a temporary file and a rename: readers never see a
/// half-written page.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace app
