#include "app/output/gallery.h"
#include "app/output/number_text.h"

#include "render/output_file.h"
#include "render/escape.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

// Four decimals as the paper prints its tables (app/output/number_text.h).
std::string fixed(double v) { return decimalText(v); }

std::string vecText(const Json& v) {
  if (!v.is_array()) return "&ndash;";
  return vectorText(v.get<std::vector<double>>());
}

std::string twistText(const Json& t) {
  if (!t.is_array() || t.size() != 6) return "&ndash;";
  const auto g = [&](std::size_t k) {
    const double v = t[k].get<double>();
    return fmt::format("{:.4g}", std::abs(v) < 1e-12 ? 0.0 : v);
  };
  return "[" + g(0) + ", " + g(1) + ", " + g(2) + "; " + g(3) + ", " + g(4) + ", " + g(5) + "]";
}

std::string str(const Json& j, const char* key) { return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string(); }

// The load behind an analytical motion, in words, with load ratios where several loads act.
std::string loadText(const Json& m) {
  if (!m.contains("load") || !m["load"].is_object()) return "&ndash;";
  const Json& l = m["load"];
  if (l.contains("loads")) {  // Eq. (16) solve over every active load
    double largest = 0.0;
    for (const Json& x : l["loads"]) largest = std::max(largest, std::abs(x["magnitude"].get<double>()));
    std::string list, ratio;
    for (const Json& x : l["loads"]) {
      list += fmt::format("{}{} {:.4g} {}", list.empty() ? "" : ", ", htmlEscape(x["constraint"].get<std::string>()), x["magnitude"].get<double>(), htmlEscape(x["unit"].get<std::string>()));
      ratio += fmt::format("{}{:.3g}", ratio.empty() ? "" : " : ", largest > 0 ? x["magnitude"].get<double>() / largest : 0.0);
    }
    return "solved (Eq. 16): " + list + "<br>ratio " + ratio + (l["in_afs"].get<bool>() ? " &mdash; in the AFS" : " &mdash; <b>not in the AFS</b> (nearest shown)");
  }
  if (l.contains("chambers")) {
    std::string list;
    for (const Json& ch : l["chambers"])
      if (ch.contains("pressure") && ch["pressure"].get<double>() > 1e-9)
        list += fmt::format("{}{} ch{} {:.3g}", list.empty() ? "" : ", ", htmlEscape(ch["constraint"].get<std::string>()), ch["load"].get<int>(), ch["pressure"].get<double>());
    return "solved chamber pressures (" + htmlEscape(str(l, "unit")) + "): " + (list.empty() ? "none" : list) +
           (l["reachable"].get<bool>() ? " &mdash; reachable"
                                       : fmt::format(" &mdash; <b>out of reach</b> (the nearest reachable motion is shown, {:.3g}&deg; away)",
                                                     l.contains("nearest_angle_deg") ? l["nearest_angle_deg"].get<double>() : 0.0)) +
           (l.contains("operating_pressure") ? fmt::format("; from the operating point, every chamber at {:.3g}", l["operating_pressure"].get<double>()) : "");
  }
  if (l.contains("pressures")) {
    std::string list;
    for (const Json& p : l["pressures"]) list += fmt::format("{}{:.3g}", list.empty() ? "" : ", ", p.get<double>());
    return htmlEscape(str(l, "constraint")) + " chambers " + list + " " + htmlEscape(str(l, "unit"));
  }
  if (l.contains("magnitude"))
    return fmt::format("{} of {} = {:.4g} {} ({})", htmlEscape(str(l, "kind")), htmlEscape(str(l, "constraint")), l["magnitude"].get<double>(), htmlEscape(str(l, "unit")),
                       htmlEscape(str(l, "chosen")));
  return "&ndash;";
}

const char* kStyle = R"css(
html { -webkit-text-size-adjust: 100%; }
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #1d1d1f; margin: 0; background: #fafafa; line-height: 1.45; overflow-wrap: anywhere; }
header, section, footer { max-width: 1180px; margin: 0 auto; padding: 0 clamp(10px, 3vw, 24px); }
header { padding-top: 28px; }
h1 { font-size: 1.7em; margin: 0 0 6px; }
h2 { font-size: 1.35em; margin: 36px 0 4px; border-bottom: 2px solid #d8d8dc; padding-bottom: 4px; }
h3 { font-size: 1.05em; margin: 22px 0 6px; }
tr.large td { color: #1f4fbf; }
nav a { margin-right: 14px; }
a { color: #1f5fbf; }
.desc { margin: 4px 0; color: #444; }
.links a { margin-right: 16px; font-size: 0.92em; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(min(440px, 100%), 1fr)); gap: 18px; margin: 14px 0; }
figure { margin: 0; background: #fff; border: 1px solid #e1e1e6; border-radius: 6px; padding: 8px; }
figure img, figure video { width: 100%; height: auto; display: block; }
figcaption { font-size: 0.86em; color: #333; margin-top: 6px; }
.viewer3d { margin-top: 6px; }
.viewer3d canvas { width: 100%; height: auto; display: block; border: 1px solid #ddd; border-radius: 4px; touch-action: none; }
.viewer3d .families { font-size: 0.82em; margin-top: 4px; display: flex; flex-wrap: wrap; gap: 4px 12px; }
.viewer3d .hint { font-size: 0.78em; color: #666; margin: 2px 0 0; }
.viewer3d .frame { position: relative; }
.viewer3d .labels3d { position: absolute; inset: 0; pointer-events: none; overflow: hidden; }
.viewer3d .labels3d span { position: absolute; transform: translate(4px, -50%); font-size: 0.78em; white-space: nowrap; text-shadow: 0 0 2px #fff, 0 0 2px #fff; }
.viewer3d .swatch { display: inline-block; width: 0.8em; height: 0.8em; margin-left: 3px; border: 1px solid #999; vertical-align: -1px; }
.viewer3d .actuation { margin-top: 6px; border: 1px solid #ddd; border-radius: 4px; padding: 4px 8px; font-size: 0.85em; max-width: 100%; box-sizing: border-box; }
.viewer3d .actuation summary { font-weight: bold; cursor: pointer; }
.viewer3d .actuation .status[data-state="limit"], .viewer3d .actuation .status[data-state="error"] { color: #a40000; }
.viewer3d .actuation fieldset { border: 0; padding: 0; margin: 4px 0; display: flex; flex-wrap: wrap; gap: 4px 12px; }
.viewer3d .actuation .sliders label { display: grid; grid-template-columns: minmax(7em, 11em) minmax(0, 1fr) 6.5em; gap: 6px; align-items: center; }
.viewer3d .actuation input[type=range] { width: 100%; min-width: 0; }
.viewer3d .actuation output { font-variant-numeric: tabular-nums; }
.viewer3d .actuation dl { display: grid; grid-template-columns: auto minmax(0, 1fr); gap: 1px 8px; margin: 6px 0; }
.viewer3d .actuation dt { color: #555; }
.viewer3d .actuation dd { margin: 0; font-variant-numeric: tabular-nums; overflow-wrap: anywhere; }
.viewer3d .actuation textarea { width: 100%; box-sizing: border-box; font-family: monospace; font-size: 0.9em; }
figcaption b { display: block; color: #111; }
.table { overflow-x: auto; max-width: 100%; margin: 6px 0 14px; }
table { border-collapse: collapse; font-size: 0.88em; background: #fff; overflow-wrap: normal; }
th, td { border: 1px solid #d8d8dc; padding: 4px 8px; text-align: left; vertical-align: top; }
td { min-width: 4em; max-width: 30em; }
th { background: #f0f0f4; }
td.num { font-family: "DejaVu Sans Mono", monospace; white-space: nowrap; }
td.load { min-width: 14em; }
.error { background: #fdecea; border: 1px solid #e57373; color: #8a1c1c; padding: 10px 14px; border-radius: 6px; font-family: "DejaVu Sans Mono", monospace; white-space: pre-wrap; }
.note { color: #555; font-style: italic; }
.broken { outline: 3px solid #d32f2f; }
figure.stale img, figure.stale video { opacity: 0.45; }
.stale-mark { margin: 0 0 6px; color: #8a5a00; font-size: 0.86em; font-weight: bold; }
#image-status { color: #8a1c1c; font-weight: bold; }
footer { color: #666; font-size: 0.85em; padding: 30px 24px; }
)css";

// Marks images that fail to load (and says so on the page); the counts also let a
// headless browser check the page.
const char* kImageCheck = R"js(
window.addEventListener('load', function () {
  var broken = [];
  for (var i = 0; i < document.images.length; ++i) {
    var im = document.images[i];
    if (!(im.complete && im.naturalWidth > 0)) { broken.push(im.getAttribute('src')); im.classList.add('broken'); }
  }
  document.body.setAttribute('data-document-width', String(document.documentElement.scrollWidth));
  document.body.setAttribute('data-viewport-width', String(window.innerWidth));
  document.body.setAttribute('data-images', String(document.images.length));
  document.body.setAttribute('data-broken-images', String(broken.length));
  if (broken.length) document.getElementById('image-status').textContent = 'Images that did not load: ' + broken.join(', ');
});
)js";

// Watch mode: status.js sets window.factWatch; a new version means new output.
const char* kLiveReload = R"js(
(function () {
  function poll() {
    var s = document.createElement('script');
    s.src = 'status.js?t=' + Date.now();
    s.onload = function () {
      s.remove();
      if (window.factWatch && window.factWatch.version !== FACT_PAGE_VERSION) location.reload();
    };
    s.onerror = function () { s.remove(); };
    document.head.appendChild(s);
  }
  setInterval(poll, 500);
})();
)js";

}  // namespace

std::string htmlEscape(const std::string& text) { return render::xmlEscape(text); }

// A file beside the page as an attribute's link: URL-encoded, so '#', '?' and '%' in a
// scene's file name stay in the name, then HTML-escaped.
std::string linkTo(const std::string& file) { return htmlEscape(render::urlPathEscape(file)); }

std::string viewCaption(const Scene& scene, const ViewSpec& view, const Json& analysis) {
  std::vector<std::string> parts;
  const std::string pfs = analysis.is_object() ? str(analysis["freedom_space"], "type") : "";
  const std::string afs = analysis.is_object() && analysis.contains("afs") ? str(analysis["afs"], "type") : "";
  bool tca = false;
  for (const TcaSpec& t : scene.tcas) tca = tca || t.hasChambers;
  for (const fact::Constraint& c : scene.mechanism.constraints) tca = tca || c.kind == fact::ConstraintKind::Tca;
  if (view.mechanism)
    parts.push_back(std::string("Grey: the stage, the ground and the ") + (tca ? "TCA legs" : "wire legs") +
                    (view.cutaway ? ", cut open on the side facing the camera to show the three chambers" : ""));
  if (view.freedomSpace)
    parts.push_back("The passive freedom space" + (pfs.empty() ? std::string() : " (" + pfs + ")") +
                    ": red lines are rotation axes, black arrows translations, green striped lines screws");
  if (view.constraintSpace) parts.push_back("Blue lines W₁, W₂… are the constraint lines: the legs' axes, along which they impart pure forces");
  if (view.afs)
    parts.push_back("The active freedom space" + (afs.empty() ? std::string() : " (" + afs + ")") +
                    ", the motions the legs drive: a translucent red plane of rotation lines, or red lines and black arrows");
  if (!view.motions.empty()) {
    std::string names;
    for (std::size_t k = 0; k < view.motions.size(); ++k) {
      // A motion the legs cannot make is drawn as the nearest they can, and said to be.
      std::string name = view.motions[k];
      if (analysis.is_object() && analysis.contains("motions"))
        for (const Json& m : analysis["motions"])
          if (str(m, "name") == name && m.contains("load") && m["load"].is_object() && m["load"].contains("nearest_angle_deg"))
            name = fmt::format("the nearest reachable motion to '{}', {:.3g}° from it: the legs cannot make '{}' itself", name, m["load"]["nearest_angle_deg"].get<double>(),
                               name);
      names += (k ? ", " : "") + fmt::format("T{} {}", k + 1, name);
    }
    const bool large = scene.model.with(view.model).model == MotionModel::Large;
    if (large)
      parts.push_back("Motions (" + names + "): large deflection, solved with every leg a rod: the twist axes are the solved finite screws, and the "
                      "stage and legs stand at the solved pose and shapes, not exaggerated (one solved pose is drawn solid over the rest pose, "
                      "drawn faint; several are translucent); each motion in its own colour, as the key gives it, measured axes dashed");
    else
      parts.push_back("Motions (" + names + "): each twist axis in its own colour, as the key gives it (translations as arrows, screws banded), measured axes dashed" +
                      (view.exaggeration != 1.0 ? fmt::format("; moved stages translucent, exaggerated {:g}×", view.exaggeration) : std::string("; moved stages translucent")));
  }
  std::string out;
  for (const std::string& p : parts) out += p + ". ";
  return out;
}

std::string analysisTablesHtml(const Json& r) {
  if (!r.is_object()) return "";
  const Json& u = r["units"];
  const std::string L = htmlEscape(str(u, "length")), F = htmlEscape(str(u, "force"));
  std::ostringstream h;
  const Json& pfs = r["freedom_space"];
  const Json& cs = r["constraint_space"];
  const Json& st = r["constraint_status"];
  h << "<h3>FACT analysis</h3>\n<div class=\"table\"><table class=\"summary\">\n";
  h << "<tr><th>Constraints</th><td>" << r["constraints"].size() << " legs, m = " << st["m"].get<int>() << " independent</td></tr>\n";
  h << "<tr><th>Passive DOF</th><td>n = " << st["n"].get<int>() << " (Eq. 1: n + m = 6" << (st["eq1_holds"].get<bool>() ? "" : " fails") << ")</td></tr>\n";
  h << "<tr><th>Constraint status</th><td>" << htmlEscape(str(st, "summary")) << "</td></tr>\n";
  h << "<tr><th>PFS (freedom space)</th><td><b>" << htmlEscape(str(pfs, "type")) << "</b>: " << htmlEscape(str(pfs, "description")) << "</td></tr>\n";
  h << "<tr><th>Constraint space</th><td>" << htmlEscape(str(cs, "description")) << "</td></tr>\n";
  if (r.contains("afs")) {
    const Json& afs = r["afs"];
    h << "<tr><th>AFS (active freedom space)</th><td><b>" << htmlEscape(str(afs, "type")) << "</b>, dimension " << afs["dimension"].get<int>() << ": "
      << htmlEscape(str(afs, "description")) << "</td></tr>\n";
  }
  h << "</table></div>\n";

  h << "<h3>Legs</h3>\n<div class=\"table\"><table>\n<tr><th>name</th><th>kind</th><th>ground end (" << L << ")</th><th>stage end (" << L << ")</th><th>length (" << L
    << ")</th><th>active</th><th>loads</th></tr>\n";
  for (const Json& c : r["constraints"])
    h << "<tr><td>" << htmlEscape(str(c, "name")) << "</td><td>" << htmlEscape(str(c, "kind")) << "</td><td class=\"num\">" << vecText(c["from"])
      << "</td><td class=\"num\">" << vecText(c["to"]) << "</td><td class=\"num\">" << fixed(c["length"].get<double>()) << "</td><td>"
      << (c["active"].get<bool>() ? "yes" : "no") << "</td><td>" << c["loads"].get<int>() << "</td></tr>\n";
  h << "</table></div>\n";

  if (r.contains("afs") && r["afs"].contains("twists") && !r["afs"]["twists"].empty()) {
    h << "<h3>AFS: stage twist per unit load (Eq. 13)</h3>\n<div class=\"table\"><table>\n<tr><th>leg</th><th>j</th><th>load</th><th>twist [&omega; (rad); v (" << L
      << ")] per</th></tr>\n";
    for (const Json& t : r["afs"]["twists"])
      h << "<tr><td>" << htmlEscape(str(t, "constraint")) << "</td><td>" << t["load"].get<int>() << "</td><td>" << htmlEscape(str(t, "kind"))
        << "</td><td class=\"num\">" << twistText(t["twist"]) << " per " << htmlEscape(str(t, "per")) << "</td></tr>\n";
    h << "</table></div>\n";
  }

  if (r.contains("motions") && !r["motions"].empty()) {
    // Two tables, so that each fits a laptop's width without a scroller: the motions at the
    // reference point (Table 2's comparison, with the loads that make them), then their
    // screw axes.
    h << "<h3>Stage motions (Eq. 17, as in Table 2)</h3>\n<div class=\"table\"><table class=\"motions\">\n<tr><th>motion</th><th>source</th><th>load</th><th>&Delta;&theta; (rad)</th>"
      << "<th>X'Y'Z' rotation (rad)</th><th>X'Y'Z' translation (" << L << ")</th></tr>\n";
    for (const Json& m : r["motions"]) {
      h << "<tr><td>" << htmlEscape(str(m, "name")) << "</td><td>" << htmlEscape(str(m, "source")) << "</td><td class=\"load\">" << loadText(m) << "</td><td class=\"num\">"
        << (m["dtheta"].is_number() ? fixed(m["dtheta"].get<double>()) : "&ndash;") << "</td><td class=\"num\">" << vecText(m["at_reference"]["rotation"])
        << "</td><td class=\"num\">" << vecText(m["at_reference"]["translation"]) << "</td></tr>\n";
      if (m.contains("large")) {
        // The same motion solved with the legs as rods, read by the paper's three-point script.
        const Json& g = m["large"];
        const Json& t = g["three_point"];
        std::string load = loadText(Json{{"load", g["load"]}});
        if (g["load"].contains("chamber_forces")) load = htmlEscape(fmt::format("chamber forces {} {}", vecText(g["load"]["chamber_forces"]), str(g["load"], "force_unit")));
        if (!g["converged"].get<bool>()) load += " &mdash; <b>" + htmlEscape(str(g, "message")) + "</b>";
        h << "<tr class=\"large\"><td>&nbsp;&nbsp;&#8627; large deflection</td><td>rods, solved</td><td class=\"load\">" << load << "</td><td class=\"num\">"
          << (t["dtheta"].is_number() ? fixed(t["dtheta"].get<double>()) : "&ndash;") << "</td><td class=\"num\">" << vecText(t["at_reference"]["rotation"])
          << "</td><td class=\"num\">" << vecText(t["at_reference"]["translation"]) << "</td></tr>\n";
      }
      if (m.contains("vs_measured")) {
        const Json& c = m["vs_measured"];
        const auto errors = [](const Json& rel) {
          std::string out;
          const char* axis[] = {"X'", "Y'", "Z'"};
          for (std::size_t k = 0; k < 3; ++k)
            if (!rel[k].is_null()) out += fmt::format("{}{} {:+.1f}&nbsp;%", out.empty() ? "" : ", ", axis[k], 100.0 * rel[k].get<double>());
          return out.empty() ? std::string("&ndash;") : out;
        };
        h << "<tr class=\"note\"><td colspan=\"6\">&nbsp;&nbsp;translation against " << htmlEscape(str(c, "motion")) << ": linear " << errors(c["linear"]["translation_relative"])
          << (c.contains("large") ? "; large deflection " + errors(c["large"]["translation_relative"]) : std::string()) << "</td></tr>\n";
      }
    }
    h << "</table></div>\n<p class=\"note\">X'Y'Z' rotations and translations are those of the stage reference point "
      << (r["motions"].empty() ? "" : vecText(r["motions"][0]["at_reference"]["point"])) << " " << L << "; forces in " << F << ".</p>\n";
    h << "<h3>Their screw axes (Eq. 17)</h3>\n<div class=\"table\"><table class=\"axes\">\n<tr><th>motion</th><th>&Delta;&theta; (rad)</th><th>v</th><th>c (" << L
      << ")</th><th>p (" << L << "/rad)</th></tr>\n";
    const auto pitch = [](const Json& x) {
      if (x.contains("p") && x["p"].is_number()) return fixed(x["p"].get<double>());
      if (x.contains("p") && x["p"].is_string()) return htmlEscape(x["p"].get<std::string>());
      return std::string("&ndash;");
    };
    for (const Json& m : r["motions"]) {
      h << "<tr><td>" << htmlEscape(str(m, "name")) << "</td><td class=\"num\">" << (m["dtheta"].is_number() ? fixed(m["dtheta"].get<double>()) : "&ndash;")
        << "</td><td class=\"num\">" << vecText(m["v"]) << "</td><td class=\"num\">" << vecText(m["c"]) << "</td><td class=\"num\">" << pitch(m) << "</td></tr>\n";
      if (m.contains("large")) {
        const Json& t = m["large"]["three_point"];
        h << "<tr class=\"large\"><td>&nbsp;&nbsp;&#8627; large deflection</td><td class=\"num\">" << (t["dtheta"].is_number() ? fixed(t["dtheta"].get<double>()) : "&ndash;")
          << "</td><td class=\"num\">" << vecText(t["v"]) << "</td><td class=\"num\">" << vecText(t["c"]) << "</td><td class=\"num\">" << pitch(t) << "</td></tr>\n";
      }
    }
    h << "</table></div>\n";
  }
  return h.str();
}

std::string pageHtml(const std::vector<GallerySection>& sections, const PageOptions& o) {
  std::ostringstream h;
  const std::string bust = o.live ? fmt::format("?v={}", o.version) : "";
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
    << htmlEscape(o.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<header>\n<h1>" << htmlEscape(o.title) << "</h1>\n";
  if (!o.intro.empty()) h << "<p class=\"desc\">" << htmlEscape(o.intro) << "</p>\n";
  if (sections.size() > 1) {
    h << "<nav>";
    for (const GallerySection& s : sections) h << "<a href=\"#" << linkTo(s.id) << "\">" << htmlEscape(s.title) << "</a>";
    h << "</nav>\n";
  }
  h << "<p id=\"image-status\"></p>\n</header>\n";
  for (const GallerySection& s : sections) {
    h << "<section id=\"" << linkTo(s.id) << "\">\n<h2>" << htmlEscape(s.title) << "</h2>\n";
    if (!s.description.empty()) h << "<p class=\"desc\">" << htmlEscape(s.description) << "</p>\n";
    if (!s.error.empty()) h << "<div class=\"error\" id=\"error\">" << htmlEscape(s.error) << "</div>\n";
    if (!s.note.empty()) h << "<p class=\"note\" id=\"status\">" << htmlEscape(s.note) << "</p>\n";
    if (!s.links.empty()) {
      h << "<p class=\"links\">";
      for (const auto& [text, href] : s.links) h << "<a href=\"" << linkTo(href) << "\">" << htmlEscape(text) << "</a>";
      h << "</p>\n";
    }
    if (!s.items.empty()) {
      h << "<div class=\"figures\">\n";
      for (const GalleryItem& it : s.items) {
        h << (it.stale ? "<figure class=\"stale\"><p class=\"stale-mark\">Stale: drawn from an earlier save, being redrawn</p>" : "<figure>");
        const std::string src = linkTo(it.file) + bust;
        if (it.kind == GalleryItem::Kind::Animation && std::filesystem::path(it.file).extension() == ".mp4")
          h << "<video controls loop muted src=\"" << src << "\"></video>";
        else if (it.kind == GalleryItem::Kind::Animation && std::filesystem::path(it.file).extension().empty())
          h << "<a href=\"" << src << "\">frames</a>";
        else
          // Full size on a click; for a reader who cannot see it, the alt text says what it shows.
          h << "<a href=\"" << linkTo(it.file) << "\"><img src=\"" << src << "\" alt=\"" << htmlEscape(it.caption.empty() ? it.title : it.caption) << "\"></a>";
        if (o.viewer && !it.model.empty())
          h << "<div class=\"viewer3d\" data-id=\"" << htmlEscape(it.model) << "\" data-model=\"" << linkTo(it.model + ".js") << bust << "\" data-robot=\""
            << linkTo(it.model + ".robot.js") << bust << "\"><button type=\"button\">3D view</button></div>";
        h << "<figcaption><b>" << htmlEscape(it.title) << "</b><span class=\"caption\">" << htmlEscape(it.caption) << "</span>";
        for (const auto& [text, href] : it.links) h << " <a href=\"" << linkTo(href) << "\">" << htmlEscape(text) << "</a>";
        if (!it.model.empty()) h << " <a href=\"" << linkTo(it.model) << "\">glTF</a>";
        h << "</figcaption></figure>\n";
      }
      h << "</div>\n";
    }
    h << analysisTablesHtml(s.analysis);
    h << "</section>\n";
  }
  h << "<footer>Made with FACT Studio. Twists are [&omega;; v] (rotation first), wrenches [f; &tau;] (force first); numbers are in each scene's own "
       "units, as its tables say. Equation numbers refer to &ldquo;Synthesis and Analysis of Soft Parallel Robots Comprised of Active "
       "Constraints&rdquo;.</footer>\n";
  h << "<script>" << kImageCheck << "</script>\n";
  if (o.viewer) h << "<script src=\"factstudio-viewer.js" << bust << "\"></script>\n";
  if (o.live) {
    std::string live = kLiveReload;
    live.replace(live.find("FACT_PAGE_VERSION"), 17, std::to_string(o.version));
    h << "<script>" << live << "</script>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

void writeFileAtomically(const std::string& path, const std::string& text) { render::writeFileAtomically(path, text); }

std::size_t failedScenes(const std::vector<GallerySection>& sections) {
  std::size_t n = 0;
  for (const GallerySection& s : sections) n += !s.error.empty();
  return n;
}

std::string figuresPageHtml(const std::vector<GallerySection>& sections, int scenesDrawn, std::size_t failed, int spp, bool viewer) {
  PageOptions page;
  page.viewer = viewer;
  page.intro = fmt::format("Figures and FACT analyses of {} scenes: each figure ray-traced with {} samples per pixel; the tables are the analysis of the "
                           "scene file linked beside them.",
                           scenesDrawn, spp);
  if (failed > 0) page.intro += fmt::format(" {} of {} scenes failed; their errors are shown in their sections.", failed, sections.size());
  return pageHtml(sections, page);
}

namespace {
Json linksJson(const std::vector<std::pair<std::string, std::string>>& links) {
  Json j = Json::array();
  for (const auto& [text, href] : links) j.push_back(Json::array({text, href}));
  return j;
}
std::vector<std::pair<std::string, std::string>> linksFrom(const Json& j) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Json& l : j) out.emplace_back(l.at(0).get<std::string>(), l.at(1).get<std::string>());
  return out;
}
}  // namespace

Json sectionJson(const GallerySection& s) {
  Json items = Json::array();
  for (const GalleryItem& i : s.items)
    items.push_back(Json{{"file", i.file}, {"title", i.title}, {"caption", i.caption}, {"kind", static_cast<int>(i.kind)},
                         {"links", linksJson(i.links)}, {"stale", i.stale}, {"model", i.model}});
  return Json{{"id", s.id}, {"title", s.title}, {"description", s.description}, {"links", linksJson(s.links)}, {"analysis", s.analysis},
              {"items", items}, {"error", s.error}, {"note", s.note}};
}

GallerySection sectionFromJson(const Json& j) {
  GallerySection s;
  s.id = j.at("id").get<std::string>();
  s.title = j.at("title").get<std::string>();
  s.description = j.at("description").get<std::string>();
  s.links = linksFrom(j.at("links"));
  s.analysis = j.at("analysis");
  for (const Json& i : j.at("items"))
    s.items.push_back(GalleryItem{i.at("file").get<std::string>(), i.at("title").get<std::string>(), i.at("caption").get<std::string>(),
                                  static_cast<GalleryItem::Kind>(i.at("kind").get<int>()), linksFrom(i.at("links")), i.at("stale").get<bool>(),
                                  i.at("model").get<std::string>()});
  s.error = j.at("error").get<std::string>();
  s.note = j.at("note").get<std::string>();
  return s;
}

}  // namespace app
