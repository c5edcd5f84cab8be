// The gallery `factstudio figures` writes, checked in a real browser (headless Chromium,
// installed by the set-up script) and by resolving every link it holds.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "render/png.h"
#include "support/cli_runner.h"

using Catch::Matchers::Contains;
using testing::factstudio;
using testing::Run;

namespace {

// `cmd` through the shell; stdout captured, stderr dropped (Chromium is chatty there).
Run shell(const std::string& cmd, const testing::TempDir& tmp) {
  const std::string out = tmp.file("shell-out");
  const int status = std::system((cmd + " >" + out + " 2>/dev/null </dev/null").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, testing::slurp(out), ""};
}

std::string chromium(const testing::TempDir& profile) {
  return "chromium --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars --user-data-dir=" + profile.file("profile");
}

std::vector<std::string> attributeValues(const std::string& html, const std::string& attribute) {
  std::vector<std::string> out;
  const std::regex re(attribute + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), re); it != std::sregex_iterator(); ++it) out.push_back((*it)[1].str());
  return out;
}

// The (data-images, data-broken-images) counts the page's own script sets once loaded.
std::pair<int, int> imageCounts(const std::string& dom) {
  std::smatch m;
  const std::regex re("data-images=\"([0-9]+)\" data-broken-images=\"([0-9]+)\"");
  if (!std::regex_search(dom, m, re)) return {-1, -1};
  return {std::stoi(m[1].str()), std::stoi(m[2].str())};
}

}  // namespace

TEST_CASE("The gallery: offline, every link resolves, and Chromium loads every image", "[cli][gallery][browser]") {
  testing::TempDir tmp;
  const std::string dir = tmp.file("figures");
  const Run r = factstudio("figures -o " + dir + " --scenes " + testing::source("scenes") + " --size 64x48 --spp 1 -q");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const std::string page = dir + "/index.html";
  const std::string html = testing::slurp(page);

  SECTION("one section per scene, with its figures, tables and links") {
    for (const auto& e : std::filesystem::directory_iterator(testing::source("scenes"))) {
      if (e.path().extension() != ".yaml") continue;
      const std::string stem = e.path().stem().string();
      INFO(stem);
      CHECK_THAT(html, Contains("<section id=\"" + stem + "\">"));
      CHECK_THAT(html, Contains("href=\"scenes/" + e.path().filename().string() + "\""));
      CHECK_THAT(html, Contains("href=\"" + stem + "-analysis.json\""));
    }
    CHECK_THAT(html, Contains("Stage motions (Eq. 17, as in Table 2)"));
    CHECK_THAT(html, Contains("3DOF Type 2"));
    CHECK_THAT(html, Contains("X'Y'Z' translation (in)"));  // the Fig. 10 robot's units
    CHECK_THAT(html, Contains("Blue lines W₁, W₂… are the constraint lines"));
    // What the scenes ask for beyond views: the Fig. 10 pressure sweep, its plot, and a turntable.
    CHECK_THAT(html, Contains("src=\"fig10-tca-robot-leg1-pressure-sweep.gif\""));
    CHECK_THAT(html, Contains("src=\"fig10-tca-robot-leg1-pressure-sweep-plot.svg\""));
    CHECK_THAT(html, Contains("src=\"fig10-tca-robot-robot-turntable.gif\""));
  }

  SECTION("nothing external: every src and href is a file in the folder or an anchor on the page") {
    CHECK(html.find("http://") == std::string::npos);
    CHECK(html.find("https://") == std::string::npos);
    CHECK(html.find("url(") == std::string::npos);
    std::set<std::string> ids;
    for (const std::string& id : attributeValues(html, "id")) ids.insert(id);
    int files = 0;
    for (const char* attr : {"src", "href"})
      for (const std::string& v : attributeValues(html, attr)) {
        INFO(attr << "=" << v);
        CHECK(v.rfind("//", 0) == std::string::npos);
        if (v.rfind("#", 0) == 0) {
          CHECK(ids.count(v.substr(1)) == 1);
        } else {
          CHECK(std::filesystem::exists(std::filesystem::path(dir) / v));
          ++files;
        }
      }
    CHECK(files > 30);
  }

  SECTION("every image's alt text is its caption, never its file or view name") {
    const std::regex figure("<img src=\"([^\"]*)\" alt=\"([^\"]*)\"></a>(?:<div class=\"viewer3d\"[^>]*><button type=\"button\">3D view</button></div>)?"
                            "<figcaption><b>([^<]*)</b><span class=\"caption\">([^<]*)</span>");
    int images = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), figure); it != std::sregex_iterator(); ++it, ++images) {
      const std::string src = (*it)[1], alt = (*it)[2], title = (*it)[3], caption = (*it)[4];
      INFO(src);
      CHECK(alt == caption);
      CHECK(alt != title);
      CHECK(alt.find(src) == std::string::npos);
      CHECK(alt.size() > 40);  // says what it shows
    }
    CHECK(images == static_cast<int>(attributeValues(html, "<img src").size()));
    CHECK(images >= 17);
  }

  SECTION("headless Chromium at 1366 and 390 px: the page is exactly as wide as its window (wide tables scroll in their own box)") {
    REQUIRE(shell("command -v chromium", tmp).exitCode == 0);
    // Headless windows are at least 500 px wide, so the page is loaded into a frame of the
    // width a phone has, and the frame's document reports its own widths.
    for (int width : {1366, 390}) {
      INFO("window " << width << " px wide");
      const std::string frame = dir + "/frame-" + std::to_string(width) + ".html";
      std::ofstream(frame) << "<!DOCTYPE html><html><body style=\"margin:0\"><iframe id=\"f\" src=\"index.html\" width=\"" << width
                           << "\" height=\"900\" style=\"border:0\"></iframe><script>document.getElementById('f').onload = function () {"
                              " var b = this.contentDocument.body; setTimeout(function () { document.body.setAttribute('data-inner', "
                              "b.getAttribute('data-document-width') + ' ' + b.getAttribute('data-viewport-width')); }, 200); };</script></body></html>";
      const Run dom = shell(chromium(tmp) + " --window-size=1500,900 --allow-file-access-from-files --virtual-time-budget=8000 --dump-dom file://" + frame, tmp);
      std::smatch m;
      REQUIRE(std::regex_search(dom.out, m, std::regex("data-inner=\"([0-9]+) ([0-9]+)\"")));
      CHECK(std::stoi(m[2].str()) == width);  // the frame is the window it is meant to be
      CHECK(std::stoi(m[1].str()) == width);  // and nothing in the page is wider
    }
  }

  SECTION("headless Chromium: a screenshot that is not blank, no broken images; a removed image is caught") {
    REQUIRE(shell("command -v chromium", tmp).exitCode == 0);  // installed by tools/deps.sh
    const std::string shot = tmp.file("shot.png");
    REQUIRE(shell(chromium(tmp) + " --window-size=1200,1600 --screenshot=" + shot + " file://" + page, tmp).exitCode == 0);
    const render::Png png = render::readPng(shot);
    CHECK(png.width == 1200);
    std::set<std::uint32_t> colours;
    for (std::size_t k = 0; k + 3 < png.rgba.size(); k += 4)
      colours.insert(static_cast<std::uint32_t>(png.rgba[k]) << 16 | static_cast<std::uint32_t>(png.rgba[k + 1]) << 8 | png.rgba[k + 2]);
    CHECK(colours.size() > 200);  // text, tables and rendered figures, not a blank page

    const std::size_t images = attributeValues(html, "src").size() - attributeValues(html, "<script src").size();  // images and videos
    const std::string dump = chromium(tmp) + " --virtual-time-budget=5000 --dump-dom file://" + page;
    const auto [loaded, broken] = imageCounts(shell(dump, tmp).out);
    CHECK(loaded == static_cast<int>(images));
    CHECK(broken == 0);

    std::filesystem::remove(dir + "/fig3-three-wires-fig5b-afs.png");
    const auto [loaded2, broken2] = imageCounts(shell(dump, tmp).out);
    CHECK(loaded2 == static_cast<int>(images));
    CHECK(broken2 == 1);
  }
}

TEST_CASE("The gallery's tables fit a 1366-pixel laptop screen without a scroller, X'Y'Z' in view", "[gallery][browser]") {
  testing::TempDir tmp;
  // Fig. 10, whose motions table is the widest (chamber forces of the large model), drawn small.
  std::string text = testing::shippedScene("scenes/fig10-tca-robot.yaml");
  text = std::regex_replace(text, std::regex(R"(\nanimations:\n(  .*\n)*)"), "\n");
  text = std::regex_replace(text, std::regex(R"(\nturntables:\n(  .*\n)*)"), "\n");
  text = text.substr(0, text.find("\nviews:")) + "\nviews:\n  - {name: robot, show: [mechanism]}\n";
  tmp.write("scenes/fig10.yaml", text);
  REQUIRE(factstudio("figures --scenes " + tmp.file("scenes") + " -o " + tmp.file("out") + " --size 32x24 --spp 1 -q").exitCode == 0);
  const Run r = shell("node " + testing::source("tests/web/table-widths.mjs") + " " + tmp.file("out/index.html") + " 1366", tmp);
  INFO(r.out);
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["errors"].empty());
  CHECK(j["document"].get<int>() <= j["viewport"].get<int>());
  bool sawReference = false;
  REQUIRE(j["tables"].size() >= 4);
  for (const auto& t : j["tables"]) {
    INFO(t["heading"].get<std::string>() << ": " << t["width"] << " px in " << t["room"] << " px");
    CHECK(t["width"].get<int>() <= t["room"].get<int>());
    for (const auto& c : t["columns"]) sawReference = sawReference || c.get<std::string>().rfind("X'Y'Z' translation", 0) == 0;
  }
  CHECK(sawReference);
}
