// The command line as a user meets it: help, "did you mean", --version, --set, a scene
// from standard input or a folder given as one, and a figures batch that keeps going.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <regex>

#include "render/image.h"
#include "render/png.h"
#include "support/cli_runner.h"

using Catch::Matchers::Contains;
using Json = nlohmann::json;
using testing::factstudio;
using testing::Run;
using testing::shippedScene;
using testing::source;
using testing::TempDir;

namespace {
const char* const kCommands[] = {"analyze", "loads", "points-twist", "render", "turntable", "animate", "export",
                                 "figures", "watch", "synthesize", "diff", "help", "version"};
}

TEST_CASE("help lists every command, and help COMMAND shows its usage, examples and exit codes", "[cli][help]") {
  const Run list = factstudio("help");
  REQUIRE(list.exitCode == 0);
  for (const char* c : kCommands) CHECK_THAT(list.out, Contains(std::string("\n  ") + c + " "));
  CHECK_THAT(list.out, Contains("Exit codes:"));
  for (const char* c : kCommands) {
    INFO(c);
    const Run one = factstudio(std::string("help ") + c);
    REQUIRE(one.exitCode == 0);
    CHECK_THAT(one.out, Contains(std::string("factstudio ") + c));  // the usage line
    CHECK_THAT(one.out, Contains("Examples:\n  factstudio " + std::string(c)));
    CHECK_THAT(one.out, Contains("  2  bad input"));
    CHECK(factstudio(std::string(c) + " --help").out == one.out);
  }
  CHECK_THAT(factstudio("help loads").out, Contains("Here, 1 means: the twist is not in the AFS"));
}

TEST_CASE("A misspelt command or option gets the nearest one, and exit 2", "[cli][help]") {
  const Run command = factstudio("analyse " + source("scenes/fig10-tca-robot.yaml"));
  CHECK(command.exitCode == 2);
  CHECK_THAT(command.err, Contains("'analyse' is not a command; did you mean 'analyze'?"));
  CHECK(command.out.empty());
  CHECK_THAT(factstudio("sythesize --all").err, Contains("did you mean 'synthesize'?"));
  CHECK_THAT(factstudio("rendr x.yaml").err, Contains("did you mean 'render'?"));
  const Run far = factstudio("frobnicate");
  CHECK(far.exitCode == 2);
  CHECK_THAT(far.err, Contains("'frobnicate' is not a command (factstudio help lists them)"));

  const Run option = factstudio("analyze " + source("scenes/fig10-tca-robot.yaml") + " --jsno");
  CHECK(option.exitCode == 2);
  CHECK_THAT(option.err, Contains("there is no option --jsno; did you mean --json?"));
  CHECK_THAT(factstudio("render " + source("scenes/fig10-tca-robot.yaml") + " --szie 64x48").err, Contains("did you mean --size?"));
  CHECK_THAT(factstudio("help analyse").err, Contains("did you mean 'analyze'?"));
  CHECK(factstudio("help analyse").exitCode == 2);
}

TEST_CASE("The version (--version, -V) names FACT Studio's version and the libraries it was built with", "[cli][help]") {
  for (const char* flag : {"--version", "-V", "version"}) {
    const Run v = factstudio(flag);
    INFO(flag);
    REQUIRE(v.exitCode == 0);
    CHECK(std::regex_search(v.out, std::regex("^factstudio [0-9]+\\.[0-9]+\\.[0-9]+\n")));
    for (const char* lib : {"Eigen", "Embree", "assimp", "CGAL"})
      CHECK(std::regex_search(v.out, std::regex(std::string("\n  ") + lib + " [0-9]+\\.[0-9]+(\\.[0-9]+)?\n")));
  }
}

TEST_CASE("A value set with --set replaces a scene value as an edited file would", "[cli][set]") {
  TempDir tmp;
  // The shipped Fig. 10 writes one leg as a pattern; the path names leg 1 of its literal scene.
  const std::string scene = tmp.write("fig10.yaml", shippedScene("scenes/fig10-tca-robot.yaml"));
  std::string text = testing::literalScene("scenes/fig10-tca-robot.yaml");
  const std::size_t at = text.find("diameter: 0.5298");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("diameter: 0.5298").size(), "diameter: 0.6");
  const std::string edited = tmp.write("edited.yaml", text);

  const Run set = factstudio("analyze " + scene + " --json --model linear --set constraints[0].diameter=0.6");
  const Run file = factstudio("analyze " + edited + " --json --model linear");
  const Run plain = factstudio("analyze " + scene + " --json --model linear");
  REQUIRE(set.exitCode == 0);
  REQUIRE(file.exitCode == 0);
  const Json a = Json::parse(set.out), b = Json::parse(file.out), c = Json::parse(plain.out);
  CHECK(a["stiffness"] == b["stiffness"]);
  CHECK(a["afs"] == b["afs"]);
  CHECK(a["stiffness"] != c["stiffness"]);

  // A value with a unit, in a mapping; and a list.
  const Run modulus = factstudio("analyze " + scene + " --json --model linear --set 'materials.silicone.E=632 kPa'");
  REQUIRE(modulus.exitCode == 0);
  CHECK(Json::parse(modulus.out)["stiffness"] != c["stiffness"]);
  CHECK(factstudio("analyze " + scene + " --json --model linear --set 'constraints[1].to=[-0.7787, 1.348748, 5]'").exitCode == 0);

  struct Bad {
    const char* set;
    const char* says;
  };
  for (const Bad& bad : {Bad{"constraints[7].diameter=1", "constraints in " }, Bad{"constraints[0].diameter=-1", "constraints[0].diameter: the diameter must be"},
                         Bad{"nothing.here=1", "has no nothing"}, Bad{"constraints[0]diameter", "expected PATH=VALUE"},
                         Bad{"constraints[x].diameter=1", "is not a list index"}, Bad{"constraints[0].colour=red", "constraints[0].colour: unknown field"},
                         Bad{"name.first=1", "name in"}, Bad{"constraints[0].diameter=[1, 2", "is not YAML"},
                         Bad{"units.pressure=bar", "units.pressure: unknown pressure unit 'bar'"}}) {
    INFO(bad.set);
    const Run r = factstudio("analyze " + scene + " --set '" + bad.set + "'");
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Contains(bad.says));
    CHECK(r.out.empty());
  }
}

TEST_CASE("A scene from standard input, a folder given as a scene says so", "[cli][stdin]") {
  TempDir tmp;
  const std::string scene = tmp.write("fig3.yaml", shippedScene("scenes/fig3-three-wires.yaml"));
  const Run piped = factstudio("analyze - --json", "", scene);
  const Run file = factstudio("analyze " + scene + " --json");
  REQUIRE(piped.exitCode == 0);
  Json a = Json::parse(piped.out), b = Json::parse(file.out);
  CHECK(a["scene"] == "<stdin>");
  a.erase("scene");
  b.erase("scene");
  CHECK(a == b);

  const Run broken = factstudio("analyze -", "", tmp.write("bad.yaml", "name: x\nconstraints: 3\n"));
  CHECK(broken.exitCode == 2);
  CHECK_THAT(broken.err, Contains("<stdin>:2:"));

  for (const char* command : {"analyze", "render", "watch"}) {
    const Run folder = factstudio(std::string(command) + " " + source("scenes"));
    INFO(command);
    CHECK(folder.exitCode == 2);
    CHECK_THAT(folder.err, Contains("this is a folder, not a scene file"));
  }
}

TEST_CASE("figures skips what is not a scene, draws the rest, and lists each failure with its line", "[cli][figures]") {
  TempDir tmp;
  std::filesystem::create_directories(tmp.file("scenes"));
  tmp.write("scenes/a-three-wires.yaml", shippedScene("scenes/fig3-three-wires.yaml"));
  tmp.write("scenes/b-motions.yaml", "motions:\n  - {rotation: {axis: [1, 0, 0], point: [0, 0, 0]}}\n");
  std::string broken = shippedScene("scenes/fig6-two-wires.yaml");
  broken.replace(broken.find("constraints:"), std::string("constraints:").size(), "constraints:\n  - {name: bad, kind: wire, from: [0, 0, 0], to: [0, 0, 0]}");
  const std::string brokenPath = tmp.write("scenes/c-broken.yaml", broken);
  tmp.write("scenes/d-not-yaml.yaml", "name: [unclosed\n");

  const Run r = factstudio("figures --scenes " + tmp.file("scenes") + " -o " + tmp.file("out") + " --size 64x48 --spp 1 --renderer raster");
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Contains("skipping " + tmp.file("scenes/b-motions.yaml") + ": not a scene"));
  CHECK(std::regex_search(r.err, std::regex("failed: " + brokenPath + ":[0-9]+:")));
  CHECK_THAT(r.err, Contains("failed: " + tmp.file("scenes/d-not-yaml.yaml") + ":2:"));
  CHECK(std::filesystem::exists(tmp.file("out/a-three-wires-fig3b-freedom-space.png")));
  const std::string page = testing::slurp(tmp.file("out/index.html"));
  CHECK_THAT(page, Contains("Three parallel wires"));
  CHECK_THAT(page, Contains("c-broken.yaml"));
  CHECK_THAT(page, Contains("2 of 3 scenes failed"));
  CHECK(page.find("b-motions") == std::string::npos);
}

TEST_CASE("render chooses the format by the extension, and refuses one it does not write", "[cli][render][formats]") {
  TempDir tmp;
  const std::string scene = source("scenes/fig10-tca-robot.yaml"), args = " --view fig11a-twists --size 160x120 --spp 2 -q -o ";
  for (const char* name : {"fig.png", "fig.JPG", "fig.pfm", "fig.svg", "fig.pdf"}) {
    INFO(name);
    CHECK(factstudio("render " + scene + args + tmp.file(name)).exitCode == 0);
  }
  const render::Png png = render::readPng(tmp.file("fig.png"));

  // PFM: linear floats, bottom row first; in sRGB they are the PNG's bytes.
  const std::string pfm = testing::slurp(tmp.file("fig.pfm"));
  const std::string header = "PF\n160 120\n-1.0\n";
  REQUIRE(pfm.compare(0, header.size(), header) == 0);
  REQUIRE(pfm.size() == header.size() + 160u * 120u * 3u * 4u);
  int worst = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      for (int c = 0; c < 3; ++c) {
        float v;
        std::memcpy(&v, pfm.data() + header.size() + ((static_cast<std::size_t>(119 - y) * 160 + x) * 3 + c) * 4, 4);
        worst = std::max(worst, std::abs(int(render::linearToSrgb8(v)) - int(png.rgba[(static_cast<std::size_t>(y) * 160 + x) * 4 + c])));
      }
  CHECK(worst <= 1);

  // JPEG: a baseline JPEG of the same size, as ffprobe reads it.
  const std::string jpg = testing::slurp(tmp.file("fig.JPG"));
  CHECK(jpg.compare(0, 3, "\xFF\xD8\xFF") == 0);
  TempDir probe;
  CHECK(std::system(("ffprobe -v error -show_entries stream=width,height,codec_name -of csv=p=0 " + tmp.file("fig.JPG") + " > " + probe.file("p")).c_str()) == 0);
  CHECK(testing::slurp(probe.file("p")) == "mjpeg,160,120\n");

  // SVG: well-formed XML whose key captions and labels are text elements, over the image.
  const std::string svg = testing::slurp(tmp.file("fig.svg"));
  CHECK(std::system(("/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
                     "t = [e.text for e in r.iter('{http://www.w3.org/2000/svg}text')]; "
                     "sys.exit(0 if 'FEA 5 psi (Table 3)' in t and 'T\u2081' in t and len(list(r.iter('{http://www.w3.org/2000/svg}image'))) == 1 else 1)\" " +
                     tmp.file("fig.svg")).c_str()) == 0);
  CHECK_THAT(svg, Contains("data:image/png;base64,"));
  CHECK_THAT(svg, Contains("font-family=\"DejaVu Sans"));

  // PDF: the captions are text a reader can select and search.
  CHECK(std::system(("pdftotext " + tmp.file("fig.pdf") + " " + probe.file("t.txt")).c_str()) == 0);
  CHECK_THAT(testing::slurp(probe.file("t.txt")), Contains("FEA 5 psi (Table 3)") && Contains("FEA 9.3 psi (Table 3)") && Contains("T₁"));

  for (const char* name : {"fig.tiff", "fig", "fig.png.txt"}) {
    INFO(name);
    const Run r = factstudio("render " + scene + args + tmp.file(name));
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Contains("the extension chooses the format: png, jpg (or jpeg), pfm, svg, pdf"));
    CHECK_FALSE(std::filesystem::exists(tmp.file(name)));
  }
}

namespace {
// RFC 4180 rows: quoted fields may hold commas and doubled quotes.
std::vector<std::vector<std::string>> readCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') rows.back().back() += '"', ++i;
      else if (c == '"') quoted = false;
      else rows.back().back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') rows.back().emplace_back();
    else if (c == '\n') rows.emplace_back(1);
    else rows.back().back() += c;
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}
}  // namespace

TEST_CASE("analyze --csv writes the tables with units in the headers and the report's numbers", "[cli][csv]") {
  TempDir tmp;
  const std::string scene = tmp.write("fig10.yaml", shippedScene("scenes/fig10-tca-robot.yaml"));
  const std::string named = "--set 'actuation[2].name=leg1, \"as printed\"'";
  const Run r = factstudio("analyze " + scene + " --json " + named + " --csv " + tmp.file("tables"));
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  for (const char* f : {"constraints.csv", "stiffness.csv", "freedom_space.csv", "afs.csv", "motions.csv"})
    CHECK(std::filesystem::exists(tmp.file(std::string("tables/") + f)));

  const auto motions = readCsv(testing::slurp(tmp.file("tables/motions.csv")));
  REQUIRE(!motions.empty());
  const std::vector<std::string>& head = motions[0];
  const auto column = [&](const std::string& name) {
    const auto at = std::find(head.begin(), head.end(), name);
    REQUIRE(at != head.end());
    return static_cast<std::size_t>(at - head.begin());
  };
  const std::size_t name = column("name"), model = column("model"), dtheta = column("dtheta (rad)"), cx = column("c_x (in)"), tz = column("translation_z (in)");
  std::size_t linearRows = 0, largeRows = 0;
  for (std::size_t k = 1; k < motions.size(); ++k) {
    REQUIRE(motions[k].size() == head.size());
    const std::string& m = motions[k][model];
    (m == "linear" ? linearRows : largeRows) += 1;
    if (m != "linear") continue;
    const Json& jm = j["motions"][linearRows - 1];
    CHECK(motions[k][name] == jm["name"].get<std::string>());
    CHECK(std::stod(motions[k][dtheta]) == jm["dtheta"].get<double>());  // full precision: the same double
    CHECK(std::stod(motions[k][cx]) == jm["c"][0].get<double>());
    CHECK(std::stod(motions[k][tz]) == jm["at_reference"]["translation"][2].get<double>());
  }
  CHECK(linearRows == j["motions"].size());
  CHECK(largeRows > 0);  // the scene asks for the large model: its finite screws ride along
  CHECK(motions[2 * 2 + 1][name] == "leg1, \"as printed\"");  // quoted, and read back whole

  const auto k = readCsv(testing::slurp(tmp.file("tables/stiffness.csv")));
  REQUIRE(k.size() == 7);
  CHECK(k[0][1] == "w1 (rad)");
  CHECK(k[3][0] == "f3 (lbf)");
  CHECK(k[4][0] == "tau1 (lbf*in)");
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t c = 0; c < 6; ++c) CHECK(std::stod(k[i + 1][c + 1]) == j["stiffness"]["K_TW"][i][c].get<double>());
  CHECK(readCsv(testing::slurp(tmp.file("tables/afs.csv"))).size() == j["afs"]["twists"].size() + 1);
}

TEST_CASE("render --dpi gives a figure its size on paper: the SVG's inches, the PDF's page, the PNG's pHYs", "[cli][render][formats]") {
  TempDir tmp;
  const std::string scene = source("scenes/fig3-three-wires.yaml"), args = " --view fig3c-constraints --size 300x150 --spp 1 -q ";
  // 300 x 150 pixels at 150 dpi: 2 x 1 in, a 144 x 72 pt page.
  REQUIRE(factstudio("render " + scene + args + "--dpi 150 -o " + tmp.file("f.svg")).exitCode == 0);
  CHECK_THAT(testing::slurp(tmp.file("f.svg")), Contains("width=\"2in\" height=\"1in\" viewBox=\"0 0 300 150\""));
  REQUIRE(factstudio("render " + scene + args + "--dpi 150 -o " + tmp.file("f.pdf")).exitCode == 0);
  CHECK(std::system(("pdfinfo " + tmp.file("f.pdf") + " > " + tmp.file("info.txt")).c_str()) == 0);
  CHECK_THAT(testing::slurp(tmp.file("info.txt")), Contains("Page size:") && Contains(" 144 x 72 pts"));
  // The PNG says 300 dpi unless told otherwise: 11811 pixels per metre, in its pHYs chunk.
  const auto pHYs = [](const std::string& png) {
    const std::size_t at = png.find("pHYs");
    if (at == std::string::npos || at + 13 > png.size()) return std::make_pair(0u, -1);
    const auto u8 = [&](std::size_t k) { return static_cast<unsigned>(static_cast<unsigned char>(png[at + 4 + k])); };
    return std::make_pair((u8(0) << 24) | (u8(1) << 16) | (u8(2) << 8) | u8(3), static_cast<int>(u8(8)));
  };
  REQUIRE(factstudio("render " + scene + args + "-o " + tmp.file("f.png")).exitCode == 0);
  CHECK(pHYs(testing::slurp(tmp.file("f.png"))) == std::make_pair(11811u, 1));  // unit 1: the metre
  REQUIRE(factstudio("render " + scene + args + "--dpi 600 -o " + tmp.file("g.png")).exitCode == 0);
  CHECK(pHYs(testing::slurp(tmp.file("g.png"))) == std::make_pair(23622u, 1));
  // A DPI that is no size at all.
  CHECK(factstudio("render " + scene + args + "--dpi 0 -o " + tmp.file("h.png")).exitCode == 2);
  CHECK_FALSE(std::filesystem::exists(tmp.file("h.png")));
}
