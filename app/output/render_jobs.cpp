#include "app/output/render_jobs.h"

#include "render/output_file.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "app/output/animate.h"
#include "app/output/figures.h"
#include "render/png.h"
#include "render/rasterizer.h"
#include "render/annotation.h"
#include "render/image_file.h"
#include "render/vector_figure.h"
#include "render/turntable.h"

namespace app {

std::pair<int, int> parseSize(const std::string& text) {
  const auto x = text.find('x');
  try {
    std::size_t a = 0, b = 0;
    const int w = std::stoi(text.substr(0, x), &a);
    const int h = std::stoi(text.substr(x + 1), &b);
    if (x == std::string::npos || a != x || b != text.size() - x - 1) throw std::invalid_argument(text);
    return {w, h};
  } catch (const std::exception&) {
    throw UnitError("--size: expected WIDTHxHEIGHT in pixels, e.g. 640x480, got \"" + text + "\"");
  }
}

// Progress on stderr: a rewritten line on a terminal, a line per 25% otherwise.
render::Progress progressPrinter(const std::string& what, bool quiet) {
  if (quiet) return {};
  const bool tty = ::isatty(2);
  auto last = std::make_shared<int>(-1);
  return [what, tty, last](double f) {
    const int pct = static_cast<int>(f * 100.0);
    const int step = tty ? pct : pct / 25 * 25;
    if (step == *last) return;
    *last = step;
    if (tty)
      std::cerr << "\r" << what << " " << pct << "%" << (pct == 100 ? "\n" : "") << std::flush;
    else
      std::cerr << what << " " << step << "%\n";
  };
}

render::RenderSettings settingsFor(const ViewSpec& view, const RenderOptions& o) {
  render::RenderSettings rs;
  rs.width = view.width > 0 ? view.width : 960;
  rs.height = view.height > 0 ? view.height : 720;
  if (!o.size.empty()) std::tie(rs.width, rs.height) = parseSize(o.size);
  rs.samplesPerPixel = o.spp;
  rs.noiseThreshold = o.noise;
  rs.threads = o.threads;
  rs.seed = o.seed;
  rs.transparentBackground = o.alpha;
  rs.cancelled = o.cancelled;
  rs.validate();
  return rs;
}

geometry::Figure renderView(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const RenderOptions& o, const std::string& out) {
  const render::RenderSettings rs = settingsFor(view, o);
  const std::string label = std::filesystem::path(scene.path).stem().string() + " " + view.name;
  const std::optional<render::ImageFormat> format = render::imageFormatOf(out);
  if (!format) throw UnitError("--output: " + out + ": an image file ends in " + render::imageFormatList());
  geometry::Figure figure = figureFor(scene, a, view);
  if (render::isVector(*format)) {
    render::Annotations placed;
    const render::Image plain = renderFigure(scene, view, figure, rs, o.renderer == "raster", progressPrinter("render " + label, o.quiet), &placed, false);
    const std::string title = scene.name + " - " + view.name;
    if (*format == render::ImageFormat::kSvg) render::writeSvgFigure(plain, placed, title, out, o.alpha, o.dpi);
    else render::writePdfFigure(plain, placed, title, out, o.alpha, o.dpi);
  } else {
    const render::Image img = renderFigure(scene, view, figure, rs, o.renderer == "raster", progressPrinter("render " + label, o.quiet));
    switch (*format) {
      case render::ImageFormat::kJpeg: render::writeJpeg(img, out); break;
      case render::ImageFormat::kPfm: render::writePfm(img, out); break;
      default: render::writePng(img, out, o.alpha, render::PngEffort::kSmall, o.dpi); break;
    }
  }
  if (!o.quiet) std::cerr << "wrote " << out << "\n";
  return figure;
}

void renderPanelFile(const Scene& scene, const fact::Analysis& a, const Scene::PanelSpec& spec, const RenderOptions& o, const std::string& out) {
  const render::RenderSettings rs = settingsFor(findView(scene, spec.views.front()), o);
  const std::string label = std::filesystem::path(scene.path).stem().string() + " " + spec.name;
  const render::Image img = renderPanel(scene, a, spec, rs, o.renderer == "raster", progressPrinter("panel " + label, o.quiet));
  render::writePng(img, out, o.alpha, render::PngEffort::kSmall, o.dpi);
  if (!o.quiet) std::cerr << "wrote " << out << "\n";
}

SweepOutputs animateSweep(const Scene& scene, const fact::Analysis& a, const std::string& viewName, const std::string& actuation, const std::string& sweepText,
                          int frames, double exaggeration, const RenderOptions& ro, const std::string& outPath) {
  const ViewSpec view = viewName.empty() ? viewsOf(scene).front() : findView(scene, viewName);
  const render::RenderSettings rs = settingsFor(view, ro);
  const auto [p0, p1] = parseSweep(sweepText, scene.units);
  const PressureSweep sweep = sweepPressures(scene, a, actuation, p0, p1, frames);
  const auto figureOf = [&](int k) {
    const FrameState state = sweepFrame(scene, sweep, static_cast<std::size_t>(k), exaggeration > 0 ? exaggeration : view.exaggeration);
    return figureFor(scene, a, view, &state);
  };
  // One camera for the whole sweep, framing its first and its last pose.
  geometry::Figure ends = figureOf(0);
  for (geometry::Part& p : figureOf(static_cast<int>(sweep.frames.size()) - 1).parts) ends.parts.push_back(std::move(p));
  const render::Camera camera = framedCamera(scene, view, ends, rs.width, rs.height);
  const render::Font font;
  // Frames are drawn in order, each label held where the frame before put it while its
  // anchor barely moves (the camera is still).
  render::FrameAnnotator annotate;
  const auto frame = [&](int k) {
    const geometry::Figure figure = figureOf(k);
    render::Image img = ro.renderer == "raster" ? render::Rasterizer(figure).render(camera, rs) : render::RayTracer(figure).render(camera, rs);
    annotate(img, figure, camera, font);
    return img;
  };
  const std::string written = render::writeFrames(static_cast<int>(sweep.frames.size()), frame, outPath, ro.alpha, progressPrinter("animate " + actuation, ro.quiet),
                                                  [&](const std::string& note) { std::cerr << "factstudio: " << note << "\n"; });
  // The plot beside the animation, as SVG and PNG with its data as CSV: OUT-plot.*, or
  // plot.* inside a folder of frames.
  const std::filesystem::path out(written);
  const std::filesystem::path plot = std::filesystem::is_directory(out) ? out / "plot.svg" : out.parent_path() / (out.stem().string() + "-plot.svg");
  const render::Plot drawn = sweepPlot(scene, sweep);
  render::writeFileAtomically(plot.string(), render::plotSvg(drawn, font));
  render::writePng(render::plotImage(drawn, font), std::filesystem::path(plot).replace_extension(".png").string());
  render::writeFileAtomically(std::filesystem::path(plot).replace_extension(".csv").string(), sweepCsv(scene, sweep));
  if (!ro.quiet) std::cerr << "wrote " << written << " and " << plot.string() << " (with .png and .csv)\n";
  return {written, plot.string(), sweep.stopped};
}

std::string renderSceneTurntable(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, int frames, const RenderOptions& ro,
                                 const std::string& outPath) {
  const render::RenderSettings rs = settingsFor(view, ro);
  const geometry::Figure figure = figureFor(scene, a, view);
  const render::RayTracer tracer(figure);  // built once for every frame
  const render::Font font;
  // Every frame keeps its key and labels, placed for what that frame shows.
  const auto annotateFrame = [&](render::Image& image, const render::Camera& camera) { render::annotate(image, figure, camera, font); };
  const std::string written =
      render::renderTurntable(tracer, framedCamera(scene, view, figure, rs.width, rs.height, true), rs, frames, outPath,
                              progressPrinter("turntable " + view.name, ro.quiet), [&](const std::string& note) { std::cerr << "factstudio: " << note << "\n"; }, annotateFrame);
  if (!ro.quiet) std::cerr << "wrote " << written << "\n";
  return written;
}

}  // namespace app
