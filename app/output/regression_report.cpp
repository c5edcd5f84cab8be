// The page of a regression run (app/output/regression.h): every changed view beside its
// baseline, with a wipe between the two and the heat map, and the changed numbers. It links
// only to files inside the output folder, so the folder can be kept as a CI artifact.

#include <fmt/format.h>

#include <filesystem>

#include "app/output/regression.h"
#include "render/escape.h"
#include "render/output_file.h"
#include "render/png.h"

namespace app {

namespace fs = std::filesystem;

namespace {

std::string text(const std::string& s) { return render::xmlEscape(s); }
// A file name as a link's attribute: percent-encoded, then escaped.
std::string href(const std::string& path) { return render::xmlEscape(render::urlPathEscape(path)); }

const char* kStyle = R"(
body { font: 15px/1.45 system-ui, sans-serif; margin: 1.5rem auto; max-width: 1280px; padding: 0 1rem; color: #222; }
h1 { font-size: 1.4rem; } h2 { font-size: 1.1rem; margin-top: 2rem; }
.verdict { padding: .5rem .8rem; border-radius: 4px; display: inline-block; }
.fail { background: #fde2e1; } .pass { background: #e1f5e4; }
.views { display: grid; grid-template-columns: repeat(auto-fit, minmax(240px, 1fr)); gap: .8rem; }
figure { margin: 0; } figure img { width: 100%; image-rendering: pixelated; border: 1px solid #ccc; }
figcaption { font-size: .85rem; color: #555; }
.wipe { position: relative; } .wipe img.top { position: absolute; left: 0; top: 0; clip-path: inset(0 50% 0 0); }
.wipe input { width: 100%; }
table { border-collapse: collapse; font-size: .85rem; } td, th { border: 1px solid #ddd; padding: .2rem .5rem; text-align: left; }
td.num { font-family: ui-monospace, monospace; word-break: break-all; }
)";

// The wipe: the slider uncovers the current image from the left over the baseline.
const char* kScript = R"(
for (const w of document.querySelectorAll('.wipe')) {
  const top = w.querySelector('img.top'), range = w.querySelector('input');
  const set = () => { top.style.clipPath = 'inset(0 ' + (100 - range.value) + '% 0 0)'; };
  range.addEventListener('input', set);
  set();
}
)";

}  // namespace

std::string writeRegressionReport(const RegressionResult& r, const std::string& outDir, const std::string& baselineDir) {
  const fs::path dir = fs::path(outDir) / "regression";
  render::makeOutputFolder(dir.string());
  render::makeOutputFolder((dir / "baseline").string());
  render::makeOutputFolder((dir / "heat").string());
  std::string body;
  int changedViews = 0;
  for (const ImageComparison& c : r.images) {
    if (!c.changed) continue;
    ++changedViews;
    render::copyFileAtomically((fs::path(baselineDir) / c.file).string(), (dir / "baseline" / c.file).string());
    const render::Png a = render::readPng((fs::path(baselineDir) / c.file).string()), b = render::readPng((fs::path(outDir) / c.file).string());
    const bool sameSize = a.width == b.width && a.height == b.height;
    if (sameSize) render::writePng(render::heatMap(a, b), (dir / "heat" / c.file).string());
    body += "<h2>" + text(c.file) + "</h2>\n<p>" + text(c.why) + "</p>\n<div class=\"views\">\n";
    body += "<figure><img src=\"" + href("baseline/" + c.file) + "\" alt=\"baseline\"><figcaption>baseline</figcaption></figure>\n";
    body += "<figure><img src=\"" + href("../" + c.file) + "\" alt=\"now\"><figcaption>now</figcaption></figure>\n";
    if (sameSize) {
      body += "<figure><div class=\"wipe\"><img src=\"" + href("baseline/" + c.file) + "\" alt=\"baseline\"><img class=\"top\" src=\"" + href("../" + c.file) +
              "\" alt=\"now\"></div><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"wipe from the baseline to now\">"
              "<figcaption>wipe: now on the left of the slider, the baseline on its right</figcaption></figure>\n";
      body += "<figure><img src=\"" + href("heat/" + c.file) + "\" alt=\"heat map\"><figcaption>heat map: black where equal, through red to yellow</figcaption></figure>\n";
    }
    body += "</div>\n";
  }
  if (!r.numbers.empty()) {
    body += "<h2>Changed numbers</h2>\n<table><tr><th>report</th><th>field</th><th>baseline</th><th>now</th><th>relative difference</th><th>tolerance</th></tr>\n";
    for (const NumberChange& n : r.numbers)
      body += "<tr><td>" + text(n.file) + "</td><td class=\"num\">" + text(n.field) + "</td><td class=\"num\">" + text(n.baseline) + "</td><td class=\"num\">" +
              text(n.current) + "</td><td>" + (n.tolerance > 0 ? fmt::format("{:.3g}", n.relative) : "") + "</td><td>" +
              (n.tolerance > 0 ? fmt::format("{:.3g}", n.tolerance) : "") + "</td></tr>\n";
    body += "</table>\n";
  }
  const auto list = [&](const char* title, const std::vector<std::string>& files) {
    if (files.empty()) return;
    body += std::string("<h2>") + title + "</h2>\n<ul>\n";
    for (const std::string& f : files) body += "<li>" + text(f) + "</li>\n";
    body += "</ul>\n";
  };
  list("In the baseline, not made now", r.missing);
  list("New: no baseline yet", r.added);
  list("Baseline entries refused", r.refused);
  const std::size_t compared = r.images.size();
  const std::string verdict =
      r.changed() ? fmt::format("<p class=\"verdict fail\">Changed: {} of {} views, {} numbers.</p>", changedViews, compared, r.numbers.size())
                  : fmt::format("<p class=\"verdict pass\">Unchanged: {} views and {} values of {} reports within tolerance.</p>", compared, r.valuesCompared,
                                r.reportsCompared);
  const std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
                           "<title>FACT Studio: figures against their baseline</title><style>" +
                           std::string(kStyle) + "</style></head><body>\n<h1>Figures against their baseline</h1>\n" + verdict + "\n" + body +
                           "<script>" + kScript + "</script>\n</body></html>\n";
  const std::string path = (dir / "index.html").string();
  render::writeFileAtomically(path, page);
  return path;
}

}  // namespace app
