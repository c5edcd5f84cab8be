// Golden-image regression tests: every view of every shipped scene, rendered small and
// with few samples, compared with the committed images in tests/golden.
//
// Tolerance: RMSE <= 0.5 (on the 0-255 scale) and at most 0.1% of pixels differing by
// more than 2 levels. Renders are deterministic, so on one machine the images match
// exactly; the slack absorbs floating-point differences between CPUs. Re-bless with
// tools/bless-goldens.sh after a deliberate change.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

#include "support/cli_runner.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

using testing::Run;
using testing::source;

// The tests' temporary folder is not needed to run the binary; the parameter keeps the
// call sites readable where they also write files there.
Run factstudio(const std::string& args, const testing::TempDir&) { return testing::factstudio(args); }

const std::string kSettings = " --size 160x120 --spp 4 --threads 2 --seed 1 -q";

}  // namespace

TEST_CASE("figures: every view matches its golden image", "[golden]") {
  testing::TempDir tmp;
  REQUIRE(factstudio("figures --scenes " + source("scenes") + " -o " + tmp.file("out") + kSettings, tmp).exitCode == 0);
  int compared = 0;
  for (const auto& golden : fs::directory_iterator(source("tests/golden"))) {
    if (golden.path().extension() != ".png") continue;
    const std::string name = golden.path().filename().string();
    INFO(name << " (re-bless with tools/bless-goldens.sh if the change is deliberate)");
    const std::string fresh = tmp.file("out/" + name);
    REQUIRE(fs::exists(fresh));
    const Run d = factstudio("diff " + fresh + " " + golden.path().string() + " --max-rmse 0.5 --max-pixel-fraction 0.001 --heatmap " +
                                 tmp.file("heat-" + name),
                             tmp);
    CHECK(d.exitCode == 0);
    ++compared;
  }
  CHECK(compared >= 9);
  // Every rendered view has a golden.
  for (const auto& out : fs::directory_iterator(tmp.file("out")))
    if (out.path().extension() == ".png" && out.path().stem().string().find("-plot") == std::string::npos)  // plots have their own tests
      CHECK(fs::exists(source("tests/golden/") + out.path().filename().string()));
  // The scenes' animations ride along: the Fig. 10 pressure sweep and its plot.
  CHECK(fs::exists(tmp.file("out/fig10-tca-robot-leg1-pressure-sweep.gif")));
  CHECK(fs::exists(tmp.file("out/fig10-tca-robot-leg1-pressure-sweep-plot.svg")));
}

TEST_CASE("figures: moving one leg by 1 mm fails the comparison and writes a heat map", "[golden]") {
  testing::TempDir tmp;
  // wire1 of the scene's literal form (its pattern unrolled), moved 1 mm outwards.
  const std::string shipped = testing::literalScene("scenes/fig3-three-wires.yaml");
  const std::string moved = std::regex_replace(shipped, std::regex(R"(from: \[25 mm, 0, 0\]\n    to: \[25 mm, 0, 50 mm\])"), "from: [26 mm, 0, 0]\n    to: [26 mm, 0, 50 mm]");
  REQUIRE(moved != shipped);
  const std::string scene = tmp.write("fig3-three-wires.yaml", moved);
  REQUIRE(factstudio("render " + scene + " --view fig3c-constraints -o " + tmp.file("moved.png") + kSettings, tmp).exitCode == 0);
  const std::string golden = source("tests/golden/fig3-three-wires-fig3c-constraints.png");
  const Run d = factstudio("diff " + tmp.file("moved.png") + " " + golden + " --heatmap " + tmp.file("heat.png"), tmp);
  CHECK(d.exitCode == 1);
  CHECK(fs::exists(tmp.file("heat.png")));
  // The unmoved scene, rendered the same way, passes.
  REQUIRE(factstudio("render " + source("scenes/fig3-three-wires.yaml") + " --view fig3c-constraints -o " + tmp.file("same.png") + kSettings, tmp).exitCode == 0);
  CHECK(factstudio("diff " + tmp.file("same.png") + " " + golden, tmp).exitCode == 0);
}

TEST_CASE("render: bad view settings fail clearly and leave no output file", "[render][cli]") {
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig3-three-wires.yaml");
  const std::string out = tmp.file("out.png");
  const Run unknown = factstudio("render " + scene + " --view nope -o " + out, tmp);
  CHECK(unknown.exitCode == 2);
  CHECK_THAT(unknown.err, Contains("no view named 'nope'") && Contains("fig5b-afs"));
  const Run zero = factstudio("render " + scene + " --size 0x100 -o " + out, tmp);
  CHECK(zero.exitCode == 2);
  CHECK_THAT(zero.err, Contains("out of range"));
  const Run absurd = factstudio("render " + scene + " --size 100000x100000 -o " + out, tmp);
  CHECK(absurd.exitCode == 2);
  const Run garbled = factstudio("render " + scene + " --size big -o " + out, tmp);
  CHECK(garbled.exitCode == 2);
  CHECK_THAT(garbled.err, Contains("WIDTHxHEIGHT"));
  const Run spp = factstudio("render " + scene + " --spp 0 -o " + out, tmp);
  CHECK(spp.exitCode == 2);
  CHECK_THAT(spp.err, Contains("samples per pixel"));
  CHECK_FALSE(fs::exists(out));
  const std::string badView = tmp.write("bad.yaml", "name: x\nmaterials: {m: {E: 1 GPa, G: 1 GPa}}\nconstraints:\n  - {name: a, from: [0,0,0], to: [0,0,1], diameter: 0.1, material: m}\n"
                                                    "views:\n  - {name: v, size: [0, 10]}\n");
  const Run sz = factstudio("render " + badView + " -o " + out, tmp);
  CHECK(sz.exitCode == 2);
  CHECK_THAT(sz.err, Contains("bad.yaml:6:") && Contains("views[0].size"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("diff: unreadable files and size mismatches exit 2", "[cli]") {
  testing::TempDir tmp;
  const std::string golden = source("tests/golden/fig3-three-wires-fig3c-constraints.png");
  CHECK(factstudio("diff " + golden + " " + tmp.file("missing.png"), tmp).exitCode == 2);
  REQUIRE(factstudio("render " + source("scenes/fig3-three-wires.yaml") + " --view fig3c-constraints --size 80x60 --spp 1 -q -o " + tmp.file("small.png"), tmp).exitCode == 0);
  const Run d = factstudio("diff " + golden + " " + tmp.file("small.png"), tmp);
  CHECK(d.exitCode == 2);
  CHECK_THAT(d.err, Contains("sizes differ"));
  CHECK(factstudio("diff " + golden + " " + golden, tmp).exitCode == 0);
}

TEST_CASE("turntable: a folder of frames, one per camera position, deterministic", "[turntable]") {
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig6-two-wires.yaml");
  REQUIRE(factstudio("turntable " + scene + " --frames 4 --size 48x36 --spp 1 -q -o " + tmp.file("a"), tmp).exitCode == 0);
  REQUIRE(factstudio("turntable " + scene + " --frames 4 --size 48x36 --spp 1 --threads 1 -q -o " + tmp.file("b"), tmp).exitCode == 0);
  int n = 0;
  for (const auto& f : fs::directory_iterator(tmp.file("a"))) {
    ++n;
    const std::string other = tmp.file("b/" + f.path().filename().string());
    CHECK(factstudio("diff " + f.path().string() + " " + other + " --max-rmse 0 --max-pixel-fraction 0 --threshold 0", tmp).exitCode == 0);
  }
  CHECK(n == 4);
  // The camera moves: a quarter turn changes the picture.
  CHECK(factstudio("diff " + tmp.file("a/frame-0000.png") + " " + tmp.file("a/frame-0001.png"), tmp).exitCode == 1);
}

TEST_CASE("turntable: an .mp4 through ffmpeg, and bad frame counts refused", "[turntable]") {
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig6-two-wires.yaml");
  REQUIRE(factstudio("turntable " + scene + " --frames 6 --size 64x48 --spp 1 -q -o " + tmp.file("t.mp4"), tmp).exitCode == 0);
  REQUIRE(fs::exists(tmp.file("t.mp4")));
  const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 " + tmp.file("t.mp4") +
                            " > " + tmp.file("frames.txt");
  REQUIRE(std::system(probe.c_str()) == 0);
  std::ifstream in(tmp.file("frames.txt"));
  int count = 0;
  in >> count;
  CHECK(count == 6);
  // No stray frame folder or temporary file is left beside the video.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(tmp.file(""))) entries += e.path().filename().string().rfind("std", 0) != 0 && e.path().filename() != "frames.txt";
  CHECK(entries == 1);

  const Run bad = factstudio("turntable " + scene + " --frames 0 -q -o " + tmp.file("z.mp4"), tmp);
  CHECK(bad.exitCode == 2);
  CHECK_THAT(bad.err, Contains("--frames"));
  CHECK_FALSE(fs::exists(tmp.file("z.mp4")));
}

TEST_CASE("render: a stage mesh from a file replaces the generated plate, a missing mesh is a scene error", "[render][import]") {
  testing::TempDir tmp;
  // A 60 mm square stage plate as an OBJ, in mm, beside the scene.
  tmp.write("plate.obj", "v -30 -30 50\nv 30 -30 50\nv 30 30 50\nv -30 30 50\nv -30 -30 53\nv 30 -30 53\nv 30 30 53\nv -30 30 53\n"
                         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const std::string body = "units: {length: mm, force: N}\nmaterials: {w: {E: 68 GPa, G: 25 GPa}}\nconstraints:\n"
                           "  - {name: a, from: [20, 0, 0], to: [20, 0, 50], diameter: 1, material: w}\n"
                           "  - {name: b, from: [-20, 0, 0], to: [-20, 0, 50], diameter: 1, material: w}\n";
  const std::string withMesh = tmp.write("with.yaml", "name: meshed\nstage: {mesh: plate.obj}\n" + body);
  const std::string without = tmp.write("without.yaml", "name: plain\n" + body);
  REQUIRE(factstudio("render " + withMesh + " --size 64x48 --spp 1 -q -o " + tmp.file("with.png"), tmp).exitCode == 0);
  REQUIRE(factstudio("render " + without + " --size 64x48 --spp 1 -q -o " + tmp.file("without.png"), tmp).exitCode == 0);
  CHECK(factstudio("diff " + tmp.file("with.png") + " " + tmp.file("without.png"), tmp).exitCode == 1);

  const std::string missing = tmp.write("missing.yaml", "name: lost\nstage: {mesh: nowhere.glb#stage}\n" + body);
  const Run r = factstudio("render " + missing + " -q -o " + tmp.file("lost.png"), tmp);
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Contains("missing.yaml:2:") && Contains("stage.mesh") && Contains("no such mesh file"));
  CHECK_FALSE(fs::exists(tmp.file("lost.png")));
}

TEST_CASE("animate: the requested frames, deterministic, with a plot beside them", "[animate][tca]") {
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig10-tca-robot.yaml");
  const std::string args = " --actuation leg1 --sweep 0:9.3psi --frames 5 --size 64x48 --spp 1 -q";
  REQUIRE(factstudio("animate " + scene + args + " -o " + tmp.file("a"), tmp).exitCode == 0);
  REQUIRE(factstudio("animate " + scene + args + " --threads 1 -o " + tmp.file("b"), tmp).exitCode == 0);
  int frames = 0;
  for (const auto& f : fs::directory_iterator(tmp.file("a"))) {
    if (f.path().filename().string().rfind("frame-", 0) != 0) continue;
    ++frames;
    CHECK(factstudio("diff " + f.path().string() + " " + tmp.file("b/" + f.path().filename().string()) + " --max-rmse 0 --max-pixel-fraction 0 --threshold 0", tmp)
              .exitCode == 0);
  }
  CHECK(frames == 5);
  std::ifstream plot(tmp.file("a/plot.svg"));
  std::stringstream svg;
  svg << plot.rdbuf();
  CHECK_THAT(svg.str(), Contains("<svg") && Contains("pressure (psi)") && Contains("measured"));
  // The stage moves: the last frame differs from the first (0 psi).
  CHECK(factstudio("diff " + tmp.file("a/frame-0000.png") + " " + tmp.file("a/frame-0004.png"), tmp).exitCode == 1);
}

TEST_CASE("animate: bad sweeps fail clearly and write nothing", "[animate][tca]") {
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig10-tca-robot.yaml");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--actuation leg1 --sweep -1:5psi", "negative"},
      {"--actuation leg1 --sweep 0:lots", "lots"},
      {"--actuation leg1 --sweep 0:20psi", "outside the calibration"},
      {"--actuation nobody --sweep 0:5psi", "no actuation entry with pressures, and no TCA, named 'nobody'"},
      {"--actuation leg1 --sweep 5:2psi", "must exceed"},
  };
  for (const auto& [args, expected] : cases) {
    INFO(args);
    const Run r = factstudio("animate " + scene + " " + args + " --frames 3 --size 32x24 --spp 1 -q -o " + tmp.file("out"), tmp);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Contains(expected));
    CHECK_FALSE(fs::exists(tmp.file("out")));
  }
}
