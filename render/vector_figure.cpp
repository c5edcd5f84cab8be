#include "render/vector_figure.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "render/gltf.h"  // base64
#include "render/output_file.h"
#include "render/png.h"
#include "render/ray_tracer.h"  // RenderError
#include "render/escape.h"

extern char** environ;

namespace render {

namespace {

// The linear colour as the sRGB hex an SVG viewer expects.
std::string hex(float r, float g, float b) {
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", linearToSrgb8(r), linearToSrgb8(g), linearToSrgb8(b));
  return s;
}
std::string hex(const geometry::Appearance& a) { return hex(a.r, a.g, a.b); }
std::string hex(const Rgba& c) { return hex(c.r, c.g, c.b); }

std::string box(const PixelBox& b) {
  return "x=\"" + std::to_string(b.x0) + "\" y=\"" + std::to_string(b.y0) + "\" width=\"" + std::to_string(b.x1 - b.x0) + "\" height=\"" +
         std::to_string(b.y1 - b.y0) + "\"";
}

std::string text(const std::string& s, int x, int baseline, int size, const std::string& fill, const std::string& extra = "") {
  return "<text x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(baseline) + "\" font-size=\"" + std::to_string(size) + "\" fill=\"" + fill + "\"" +
         extra + ">" + xmlEscape(s) + "</text>\n";
}

}  // namespace

std::string svgFigure(const Image& plain, const Annotations& a, const std::string& title, bool alpha, double dpi) {
  const int W = plain.width(), H = plain.height();
  // Its size on paper: inches at `dpi`; else its pixels, as a screen shows it.
  const auto size = [&](int px) {
    if (dpi <= 0) return std::to_string(px);
    std::ostringstream in;
    in << std::setprecision(6) << px / dpi << "in";
    return in.str();
  };
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\"" << size(W) << "\" height=\"" << size(H)
    << "\" viewBox=\"0 0 " << W << " " << H << "\">\n"
    << "<title>" << xmlEscape(title) << "</title>\n"
    << "<defs><pattern id=\"screw-stripes\" patternUnits=\"userSpaceOnUse\" width=\"" << std::max(4, 2 * std::max(2, a.keyTextSize / 5))
    << "\" height=\"" << std::max(4, 2 * std::max(2, a.keyTextSize / 5)) << "\" patternTransform=\"rotate(45)\">"
    << "<rect width=\"100%\" height=\"100%\" fill=\"" << hex(geometry::style::kScrew) << "\"/>"
    << "<rect width=\"50%\" height=\"100%\" fill=\"" << hex(geometry::style::kScrewStripe) << "\"/></pattern></defs>\n"
    << "<image x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" xlink:href=\"data:image/png;base64," << base64(encodePng(plain, alpha))
    << "\"/>\n"
    << "<g font-family=\"DejaVu Sans, Verdana, sans-serif\">\n";
  if (a.key.x1 > a.key.x0) {
    s << "<g class=\"key\">\n<rect " << box(a.key) << " fill=\"" << hex(kAnnotationPaper) << "\" fill-opacity=\"" << kKeyCardOpacity << "\" stroke=\""
      << hex(kKeyFrame) << "\" stroke-width=\"1\"/>\n";
    for (const KeyRow& r : a.keyRows) {
      switch (r.swatch) {
        case geometry::Swatch::kSolid: s << "<rect " << box(r.swatchBox) << " fill=\"" << hex(r.look) << "\"/>\n"; break;
        case geometry::Swatch::kStriped: s << "<rect " << box(r.swatchBox) << " fill=\"url(#screw-stripes)\"/>\n"; break;
        case geometry::Swatch::kPlane:
          s << "<rect " << box(r.swatchBox) << " fill=\"" << hex(r.look) << "\" fill-opacity=\"0.45\" stroke=\"" << hex(r.look) << "\" stroke-width=\"1\"/>\n";
          break;
        case geometry::Swatch::kMark: s << text(r.mark, r.swatchBox.x0, r.baseline, a.keyTextSize, hex(r.look)); break;
        case geometry::Swatch::kNone: break;
      }
      s << text(r.text, r.textX, r.baseline, a.keyTextSize, hex(kAnnotationInk));
    }
    s << "</g>\n";
  }
  s << "<g class=\"labels\">\n";
  for (const PlacedLabel& p : a.labels) {
    if (p.leader) {
      const double tx = std::clamp(p.anchorX, double(p.box.x0), double(p.box.x1)), ty = std::clamp(p.anchorY, double(p.box.y0), double(p.box.y1));
      s << "<line x1=\"" << p.anchorX << "\" y1=\"" << p.anchorY << "\" x2=\"" << tx << "\" y2=\"" << ty << "\" stroke=\"" << hex(p.look)
        << "\" stroke-width=\"" << std::max(1, a.textSize / 16) << "\"/>\n";
    }
    // The paper halo under the letters, as the raster labels have it.
    s << text(p.text, p.textX, p.baseline, a.textSize, hex(p.look),
              " stroke=\"" + hex(kAnnotationPaper) + "\" stroke-width=\"" + std::to_string(2 * a.labelHalo) + "\" stroke-linejoin=\"round\" paint-order=\"stroke\"");
  }
  s << "</g>\n</g>\n</svg>\n";
  return s.str();
}

void writeSvgFigure(const Image& plain, const Annotations& a, const std::string& title, const std::string& path, bool alpha, double dpi) {
  writeFileAtomically(path, svgFigure(plain, a, title, alpha, dpi));
}

void writePdfFigure(const Image& plain, const Annotations& a, const std::string& title, const std::string& path, bool alpha, double dpi) {
  OutputFile svg(path, ".svg");
  const std::string doc = svgFigure(plain, a, title, alpha, dpi);
  std::fwrite(doc.data(), 1, doc.size(), svg.stream());
  svg.closeStream();
  OutputFile pdf(path, ".pdf");
  pdf.closeStream();
  std::string program = "rsvg-convert", format = "-f", pdfFormat = "pdf", output = "-o", outPath = pdf.temporaryPath(), input = svg.temporaryPath();
  char* argv[] = {program.data(), format.data(), pdfFormat.data(), output.data(), outPath.data(), input.data(), nullptr};
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, "rsvg-convert", &actions, nullptr, argv, environ);
  ::posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw RenderError(path + ": a PDF figure needs rsvg-convert (Debian's librsvg2-bin), which could not be started (" + std::strerror(spawned) + ")");
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw RenderError(path + ": rsvg-convert could not convert the figure to PDF");
  pdf.commit();
}

}  // namespace render
