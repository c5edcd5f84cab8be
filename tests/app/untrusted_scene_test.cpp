// A scene from a stranger (a pull request to a lab's robot repository, a CI job) can do no
// harm: each case is an attack that once worked against factstudio. Writes never follow a
// planted link, names stay data in every page, script and terminal, a far vertex is an
// error and not an abort, and reads stay where they belong and end.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/temp_dir.h"

using Catch::Matchers::Contains;
using testing::factstudio;
using testing::rejected;
using testing::Run;
using testing::source;

namespace fs = std::filesystem;

namespace {

// A scene of one view, small and quick to draw: Fig. 3's wires, no meshes.
std::string smallScene(const std::string& name = "Three wires", const std::string& view = "front") {
  return "name: \"" + name +
         "\"\n"
         "units: {length: mm, force: N}\n"
         "materials: {wire: {E: 68 GPa, G: 25 GPa}}\n"
         "stage: {reference_point: [0, 0, 50]}\n"
         "constraints:\n"
         "  - {name: wire1, from: [25, 0, 0], to: [25, 0, 50], diameter: 1, material: wire}\n"
         "  - {name: wire2, from: [-12.5, 21.650635, 0], to: [-12.5, 21.650635, 50], diameter: 1, material: wire}\n"
         "  - {name: wire3, from: [-12.5, -21.650635, 0], to: [-12.5, -21.650635, 50], diameter: 1, material: wire}\n"
         "views:\n"
         "  - {name: " + view + ", show: [mechanism, freedom_space]}\n";
}

const std::string kQuick = " --size 32x24 --spp 1 -q";


}  // namespace

TEST_CASE("figures writes the scene's copy and the viewer in place of a planted link, never through it", "[untrusted][output]") {
  testing::TempDir tmp;
  fs::create_directories(tmp.file("repo/scenes"));
  tmp.write("repo/scenes/robot.yaml", smallScene());
  const std::string victim = tmp.write("victim/.bashrc", "keep me\n"), viewerVictim = tmp.write("victim/viewer-target", "keep me too\n");
  // What a pull request can commit: links where figures writes its copies.
  fs::create_directories(tmp.file("repo/figures/scenes"));
  fs::create_symlink("../../../victim/.bashrc", tmp.file("repo/figures/scenes/robot.yaml"));
  fs::create_symlink("../../victim/viewer-target", tmp.file("repo/figures/factstudio-viewer.js"));
  const Run r = factstudio("figures --scenes " + tmp.file("repo/scenes") + " -o " + tmp.file("repo/figures") + kQuick);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(testing::slurp(victim) == "keep me\n");
  CHECK(testing::slurp(viewerVictim) == "keep me too\n");
  CHECK_FALSE(fs::is_symlink(tmp.file("repo/figures/scenes/robot.yaml")));
  CHECK(testing::slurp(tmp.file("repo/figures/scenes/robot.yaml")) == smallScene());
  CHECK_FALSE(fs::is_symlink(tmp.file("repo/figures/factstudio-viewer.js")));
}

TEST_CASE("An output folder that is a link is refused, whichever command writes into it", "[untrusted][output]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("robot.yaml", smallScene());
  fs::create_directories(tmp.file("victim"));
  // figures/scenes -> victim: the scenes' copies would land in the victim's folder.
  fs::create_directories(tmp.file("out"));
  fs::create_symlink(tmp.file("victim"), tmp.file("out/scenes"));
  rejected(factstudio("figures --scenes " + tmp.file("") + " -o " + tmp.file("out") + kQuick), "out/scenes: will not write into a symbolic link");
  // The output folder itself, for every command that makes one.
  fs::create_symlink(tmp.file("victim"), tmp.file("linked"));
  rejected(factstudio("figures --scenes " + tmp.file("") + " -o " + tmp.file("linked") + kQuick), "will not write into a symbolic link");
  rejected(factstudio("analyze " + scene + " --csv " + tmp.file("linked")), "will not write into a symbolic link");
  rejected(factstudio("turntable " + scene + " --frames 2 -o " + tmp.file("linked") + kQuick), "will not write into a symbolic link");
  rejected(factstudio("sweep " + scene + " --set 'constraints[*].diameter=0.8:1.2:2' -o " + tmp.file("s.csv") + " --figures " + tmp.file("linked") + " --size 32x24"),
           "will not write into a symbolic link");
  CHECK(fs::is_empty(tmp.file("victim")));
  // A link inside the working folder, on the way to the output: a checkout's committed link.
  fs::create_directories(tmp.file("work"));
  fs::create_symlink(tmp.file("victim"), tmp.file("work/committed"));
  const std::string cmd = "cd " + tmp.file("work") + " && " + FACTSTUDIO_BIN + " analyze " + scene + " --csv committed/tables >" + tmp.file("o") + " 2>" + tmp.file("e");
  CHECK(WEXITSTATUS(std::system(cmd.c_str())) == 2);
  CHECK_THAT(testing::slurp(tmp.file("e")), Contains("committed: will not write into a symbolic link"));
  CHECK(fs::is_empty(tmp.file("victim")));
}

TEST_CASE("Outputs take the user's umask, and a frames folder holds only this run's frames", "[untrusted][output]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("robot.yaml", smallScene());
  const std::string cmd = "umask 077 && " + std::string(FACTSTUDIO_BIN) + " render " + scene + kQuick + " -o " + tmp.file("private.png");
  REQUIRE(WEXITSTATUS(std::system(cmd.c_str())) == 0);
  struct stat st {};
  REQUIRE(::stat(tmp.file("private.png").c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  // 5 frames, then 2 into the same folder: frames 2..4 of the first run would read as this one's.
  REQUIRE(factstudio("turntable " + scene + " --frames 5 -o " + tmp.file("frames") + kQuick).exitCode == 0);
  REQUIRE(fs::exists(tmp.file("frames/frame-0004.png")));
  tmp.write("frames/notes.txt", "mine\n");
  REQUIRE(factstudio("turntable " + scene + " --frames 2 -o " + tmp.file("frames") + kQuick).exitCode == 0);
  CHECK(fs::exists(tmp.file("frames/frame-0001.png")));
  CHECK_FALSE(fs::exists(tmp.file("frames/frame-0002.png")));
  CHECK_FALSE(fs::exists(tmp.file("frames/frame-0004.png")));
  CHECK(fs::exists(tmp.file("frames/notes.txt")));  // not a frame: left alone
}

TEST_CASE("Names that name files are plain, and other text holds no control characters", "[untrusted][names]") {
  testing::TempDir tmp;
  // Once script in the gallery: factModel("x");alert(document.title);("-...").
  rejected(factstudio("analyze " + tmp.write("inject.yaml", smallScene("r", "'x\");alert(document.title);(\"'"))),
           "inject.yaml:10:12: views[0].name: a view name names its output files: use 1 to 64 ASCII letters, digits and - _ . +");
  for (const std::string bad : {"a#b", "a?b", "a%b", "\"tab\\there\"", ".hidden", "../up"}) {
    INFO(bad);
    CHECK(factstudio("analyze " + tmp.write("bad.yaml", smallScene("r", bad))).exitCode == 2);
  }
  // An escape sequence in any text of a scene is refused where it is.
  rejected(factstudio("analyze " + tmp.write("esc.yaml", smallScene("\\e]0;owned\\a Robot"))), "esc.yaml:1:7: name: the text holds a control character");
  rejected(factstudio("analyze " + tmp.write("c1.yaml", smallScene("\\x9b31m Robot"))), "c1.yaml:1:7: name: the text holds a control character");
  CHECK(factstudio("analyze " + tmp.write("multi.yaml", "description: \"two\\nlines\"\n" + smallScene())).exitCode == 0);
}

TEST_CASE("Text from outside a scene reaches the terminal with its control characters shown, not obeyed", "[untrusted][names]") {
  testing::TempDir tmp;
  // A file name is the user's, not the scene's: it is printed, escaped.
  const std::string name = tmp.file("\x1b]0;owned\x07.yaml");
  const Run r = factstudio("analyze '" + name + "'");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find('\x1b') == std::string::npos);
  CHECK(r.err.find('\x07') == std::string::npos);
  CHECK_THAT(r.err, Contains("\\x1B]0;owned\\x07.yaml"));
}

TEST_CASE("The gallery links and scripts name a scene file with # ? % and quotes as the file it is", "[untrusted][names]") {
  testing::TempDir tmp;
  fs::create_directories(tmp.file("in"));
  const std::string stem = "odd #1?v=2%20\"q\"'";
  tmp.write("in/" + stem + ".yaml", smallScene("<script>alert(1)</script> & co"));
  const Run r = factstudio("figures --scenes " + tmp.file("in") + " -o " + tmp.file("out") + kQuick);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const std::string page = testing::slurp(tmp.file("out/index.html"));
  CHECK(page.find("<script>alert(1)") == std::string::npos);
  CHECK_THAT(page, Contains("&lt;script&gt;alert(1)&lt;/script&gt; &amp; co"));
  // The image's link is the file's name, URL-encoded, and that file exists.
  const std::string encoded = "odd%20%231%3Fv%3D2%2520%22q%22%27-front.png";
  CHECK_THAT(page, Contains("src=\"" + encoded + "\""));
  CHECK(fs::exists(tmp.file("out/" + stem + "-front.png")));
  CHECK_THAT(page, Contains("href=\"scenes/odd%20%231%3Fv%3D2%2520%22q%22%27.yaml\""));
  // The model's script hands the name over as a string literal: quotes escaped, nothing run.
  const std::string js = testing::slurp(tmp.file("out/" + stem + "-front.glb.js"));
  CHECK(js.rfind("factModel(\"odd #1?v=2%20\\\"q\\\"'-front.glb\", \"", 0) == 0);
}

TEST_CASE("A mesh vertex far out is the view's error, not an abort of the renderer", "[untrusted][render]") {
  testing::TempDir tmp;
  // Once SIGABRT (exit 134) in Embree's ray.valid() assertion, ending a whole figures batch.
  tmp.write("far.obj", "v 0 0 0\nv 1e20 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string scene = tmp.write("far.yaml", smallScene() + "ground: {mesh: far.obj}\n");
  const Run r = factstudio("render " + scene + kQuick + " -o " + tmp.file("far.png"));
  rejected(r, "beyond the 1000000 m from the origin");
  CHECK_FALSE(fs::exists(tmp.file("far.png")));
  // An STL at 3e38 (just inside float) the same way.
  std::string stl(84, '\0');
  stl[80] = 1;
  std::string tri(50, '\0');
  const float v[12] = {0, 0, 1, 0, 0, 0, 3e38f, 0, 0, 0, 1, 0};
  std::memcpy(tri.data(), v, sizeof v);
  tmp.write("far.stl", stl + tri);
  rejected(factstudio("render " + tmp.write("farstl.yaml", smallScene() + "ground: {mesh: far.stl}\n") + kQuick + " -o " + tmp.file("stl.png")), "beyond the");
  // In a batch, that view fails and is named; the other scene is drawn, and the page is written.
  fs::create_directories(tmp.file("batch"));
  fs::copy_file(tmp.file("far.obj"), tmp.file("batch/far.obj"));
  tmp.write("batch/a-far.yaml", smallScene() + "ground: {mesh: far.obj}\n");
  tmp.write("batch/b-fine.yaml", smallScene());
  const Run batch = factstudio("figures --scenes " + tmp.file("batch") + " -o " + tmp.file("gallery") + kQuick);
  CHECK(batch.exitCode == 1);
  CHECK_THAT(batch.err, Contains("a-far.yaml: view front: ") && Contains("beyond the"));
  CHECK(fs::exists(tmp.file("gallery/b-fine-front.png")));
  CHECK_THAT(testing::slurp(tmp.file("gallery/index.html")), Contains("1 of 2 scenes failed"));
}

TEST_CASE("A mesh's own references stay inside its folder", "[untrusted][read]") {
  testing::TempDir tmp;
  // A glTF whose buffer is "../secret/tri.bin": its bytes once became the exported vertices.
  std::string bin(36, '\0');
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(bin.data(), tri, sizeof tri);
  tmp.write("secret/tri.bin", bin);
  const std::string gltf =
      R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
          "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
          "bufferViews": [{"buffer": 0, "byteLength": 36}], "buffers": [{"uri": "URI", "byteLength": 36}]})";
  const auto withUri = [&](const std::string& uri) {
    std::string g = gltf;
    return g.replace(g.find("URI"), 3, uri);
  };
  tmp.write("meshes/inside.bin", bin);
  tmp.write("meshes/good.gltf", withUri("inside.bin"));
  tmp.write("meshes/steal.gltf", withUri("../secret/tri.bin"));
  fs::create_symlink(tmp.file("secret/tri.bin"), tmp.file("meshes/linked.bin"));
  tmp.write("meshes/linked.gltf", withUri("linked.bin"));
  const auto exportWith = [&](const std::string& mesh) {
    return factstudio("export " + tmp.write("s.yaml", smallScene() + "ground: {mesh: meshes/" + mesh + "}\n") + " -o " + tmp.file("out.glb"));
  };
  REQUIRE(exportWith("good.gltf").exitCode == 0);  // the same file, with its buffer beside it, is read
  rejected(exportWith("steal.gltf"), "lies outside the mesh's folder");
  rejected(exportWith("linked.gltf"), "lies outside the mesh's folder");
}

TEST_CASE("Under --confine every read stays in the folder, and outside files are refused alike whether or not they exist", "[untrusted][read]") {
  testing::TempDir tmp;
  tmp.write("jail/ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  tmp.write("outside/real.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  fs::create_symlink(tmp.file("outside/real.obj"), tmp.file("jail/link.obj"));
  const std::string jail = " --confine " + tmp.file("jail");
  const auto analyzeWith = [&](const std::string& mesh, const std::string& env = "") {
    return factstudio("analyze " + tmp.write("jail/s.yaml", smallScene() + "ground: {mesh: " + mesh + "}\n") + (env.empty() ? jail : ""), env);
  };
  CHECK(analyzeWith("ok.obj").exitCode == 0);
  const Run exists = analyzeWith(tmp.file("outside/real.obj")), missing = analyzeWith(tmp.file("outside/none.obj"));
  rejected(exists, "lies outside " + fs::canonical(tmp.file("jail")).string() + ", the folder this run is confined to");
  rejected(missing, "lies outside");
  const auto shape = [](std::string e, const std::string& name) { return e.replace(e.find(name), name.size(), "NAME"); };
  CHECK(shape(exists.err, "real.obj") == shape(missing.err, "none.obj"));
  rejected(analyzeWith("../outside/real.obj"), "lies outside");
  rejected(analyzeWith("link.obj"), "lies outside");
  // The environment variable does the same, for a service that runs every command confined.
  rejected(analyzeWith("link.obj", "FACTSTUDIO_CONFINE=" + tmp.file("jail")), "lies outside");
  // The scene itself, and point files.
  rejected(factstudio("analyze " + tmp.write("outside/s.yaml", smallScene()) + jail), "will not read the scene file: it lies outside");
  rejected(factstudio("points-twist --before " + tmp.write("outside/p.csv", "0,0,0\n1,0,0\n0,1,0\n") + " --after " + tmp.file("outside/p.csv") + jail),
           "will not read the points file: it lies outside");
  rejected(factstudio("analyze " + tmp.file("jail/s.yaml") + " --confine " + tmp.file("jail/nowhere")), "the confining folder is not a folder");
}

TEST_CASE("Reads end: devices, FIFOs, endless input and alias bombs", "[untrusted][read]") {
  testing::TempDir tmp;
  // /dev/zero once grew memory without bound (530 MB in 20 s), a FIFO blocked forever.
  rejected(factstudio("analyze /dev/zero"), "/dev/zero: will not read the scene file: it is a device");
  fs::create_symlink("/dev/zero", tmp.file("zero.yaml"));
  rejected(factstudio("analyze " + tmp.file("zero.yaml")), "it is a device");
  REQUIRE(::mkfifo(tmp.file("fifo.yaml").c_str(), 0644) == 0);
  rejected(factstudio("analyze " + tmp.file("fifo.yaml")), "it is a FIFO");
  rejected(factstudio("analyze -", "", "/dev/zero"), "the scene on standard input is over the limit of 64 MiB");
  fs::create_directories(tmp.file("batch"));
  fs::create_symlink("/dev/zero", tmp.file("batch/zero.yaml"));
  tmp.write("batch/fine.yaml", smallScene());
  const Run batch = factstudio("figures --scenes " + tmp.file("batch") + " -o " + tmp.file("out") + kQuick);
  CHECK(batch.exitCode == 1);
  CHECK_THAT(batch.err, Contains("zero.yaml") && Contains("device"));
  rejected(factstudio("merge " + tmp.file("zero.yaml") + " -o " + tmp.file("m.csv")), "will not read the part file: it is a device");
  // An alias bomb in --set once took 14.5 s and 1.2 GB (262 bytes of YAML).
  std::string bomb = "[&a [0,0,0,0,0,0,0,0,0,0]";
  for (char c = 'b'; c <= 'j'; ++c) bomb += std::string(", &") + c + " [*" + char(c - 1) + ",*" + char(c - 1) + ",*" + char(c - 1) + ",*" + char(c - 1) + ",*" + char(c - 1) + "]";
  bomb += "]";
  rejected(factstudio("analyze " + tmp.file("batch/fine.yaml") + " --set 'description=" + bomb + "'"), "expands to more than 10000 values through its aliases");
  rejected(factstudio("analyze " + tmp.write("bomb.yaml", smallScene() + "extra: " + bomb + "\n")), "bomb.yaml:1:1: the scene file expands to more than 1000000 values");
}

namespace {

// FNV-1a, 64 bits, as 16 hex digits: the digest a part's closing line carries, computed
// here to forge a part whose lines and closing line agree.
std::string fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The lines of `text`, each with its newline.
std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    out.push_back(text.substr(at, end == std::string::npos ? std::string::npos : end - at + 1));
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

// A part with `body` between its header and a closing line that matches it.
std::string forged(const std::string& header, const std::string& body) {
  std::size_t n = 0;
  for (char c : body) n += c == '\n';
  return header + body + "#factstudio-part-end {\"digest\":\"" + fnv1a(body) + "\",\"lines\":" + std::to_string(n) + "}\n";
}

}  // namespace

TEST_CASE("merge joins only whole parts, each row in its place, or says which part and line is wrong", "[untrusted][shards]") {
  testing::TempDir tmp;
  const std::string run = "sweep " + source("scenes/fig3-three-wires.yaml") + " --set 'constraints[*].diameter=0.8:1.2:6' -q";
  REQUIRE(factstudio(run + " -o " + tmp.file("whole.csv")).exitCode == 0);
  REQUIRE(factstudio(run + " --shard 1/2 -o " + tmp.file("p1.csv")).exitCode == 0);
  REQUIRE(factstudio(run + " --shard 2/2 -o " + tmp.file("p2.csv")).exitCode == 0);
  const Run good = factstudio("merge " + tmp.file("p2.csv") + " " + tmp.file("p1.csv"));
  REQUIRE(good.exitCode == 0);
  CHECK(good.out == testing::slurp(tmp.file("whole.csv")));

  const std::string p1 = testing::slurp(tmp.file("p1.csv")), p2 = testing::slurp(tmp.file("p2.csv"));
  const std::vector<std::string> l1 = linesOf(p1), l2 = linesOf(p2);
  REQUIRE(l2.size() == 5);  // header, three designs, closing line
  const auto mergedWith = [&](const std::string& damaged) {
    tmp.write("bad.csv", damaged);
    const Run r = factstudio("merge " + tmp.file("p1.csv") + " " + tmp.file("bad.csv") + " -o " + tmp.file("merged.csv"));
    CHECK_FALSE(fs::exists(tmp.file("merged.csv")));
    return r;
  };
  // Each once merged with exit 0 into output that differed from the unsharded run.
  rejected(mergedWith(p2.substr(0, p2.size() - 10)), "bad.csv: the part ends in the middle of a line: it was cut short");
  rejected(mergedWith(l2[0]), "bad.csv:1: the part has no closing line");
  rejected(mergedWith(l2[0] + l2[1] + l2[3] + l2[4]), "bad.csv: the part holds 2 lines between its header and its closing line, which says 3");
  rejected(mergedWith(l2[0] + l2[1] + l2[2] + l2[2] + l2[3] + l2[4]), "which says 3: lines were removed or added");
  std::string changed = p2;
  changed[changed.find(',', l2[0].size() + 2) + 1] = '9';
  rejected(mergedWith(changed), "bad.csv: the part's lines are not the ones it was written with");
  std::string crlf;
  for (const std::string& l : l2) crlf += l.substr(0, l.size() - 1) + "\r\n";
  rejected(mergedWith(crlf), "bad.csv:1: the part has CRLF line ends");
  std::string nul = p2;
  nul[l2[0].size() + l2[1].size() + 3] = '\0';
  rejected(mergedWith(nul), "bad.csv:3: the part holds a NUL byte");
  // Parts whose closing lines agree with their lines, but whose rows are not their block's.
  rejected(mergedWith(forged(l2[0], l2[1] + l1[1] + l2[3])), "bad.csv:3: the row is of item 0, but item 4 belongs here");
  rejected(mergedWith(forged(l2[0], l2[1] + l2[2])), "bad.csv: part 2/2 of 6 holds 2 rows, but its block has 3 (items 3 to 5)");
}

TEST_CASE("diff reads a PNG's size before decoding it, and refuses limits that mean nothing", "[untrusted][diff]") {
  testing::TempDir tmp;
  // 65 bytes claiming 60000 x 60000 pixels once took 43 s and 1.5 GB to refuse.
  const auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  const auto crc = [](const std::string& s) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : s) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
  };
  const auto chunk = [&](const std::string& type, const std::string& data) { return be32(std::uint32_t(data.size())) + type + data + be32(crc(type + data)); };
  const std::string ihdr = be32(60000) + be32(60000) + std::string{8, 2, 0, 0, 0};
  const std::string huge = tmp.write("huge.png", std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) + chunk("IEND", ""));
  rejected(factstudio("diff " + huge + " " + huge), "huge.png: the PNG says it is 60000x60000 pixels, over the limit");
  const std::string golden = source("tests/golden/fig3-three-wires-fig5b-afs.png");
  rejected(factstudio("diff " + golden + " " + golden + " --max-rmse nan"), "--max-rmse: must be a number from 0 up");
  rejected(factstudio("diff " + golden + " " + golden + " --threshold -5"), "--threshold: must be between 0 and 255");
  rejected(factstudio("diff " + golden + " " + golden + " --max-pixel-fraction 2"), "--max-pixel-fraction: must be between 0 and 1");
}

TEST_CASE("Numbers out of any robot's range are the user's mistake: exit 2 naming the option, never exit 3 or a silent result", "[untrusted][robust]") {
  const std::string fig10 = source("scenes/fig10-tca-robot.yaml"), fig3 = source("scenes/fig3-three-wires.yaml");
  // Each was exit 3 ("the report holds a non-finite number"), or accepted.
  rejected(factstudio("tolerance " + fig10 + " --model linear --tolerance 'constraints[*].diameter=±1e308' --samples 4 -q"),
           "±1e+308 on constraints[0].diameter (0.5298) is out of range");
  rejected(factstudio("tolerance " + fig10 + " --model linear --tolerance 'materials.*.E=±1e300%' --samples 4 -q"), "on materials.silicone.E (316 kPa) is out of range");
  rejected(factstudio("fit " + fig10 + " --model linear --measured 'FEA 5 psi (Table 3)' --free 'constraints[0].from[0]' --noise inf"),
           "--noise: the measurement noise must be a positive number");
  rejected(factstudio("loads " + fig3 + " --twist \"1e308 1e308 0 0 0 1\""), "--twist: \"1e308\" is out of range");
  rejected(factstudio("loads " + fig10 + " --twist \"0 0 0 0 0 1\" --pressures --max-pressure -1"), "--max-pressure -1: the largest chamber pressure must be positive");
  rejected(factstudio("analyze " + fig3 + " --set 'stage.reference_point=[0,0,50]x'"), "has text after its closing ]");
  rejected(factstudio("render " + fig3 + " --threads 100000 -o never.png"), "--threads: at most");
  rejected(factstudio("sweep " + fig3 + " --set 'constraints[*].diameter=0.8:1.2:3' --threads 100000"), "--threads: at most");
  rejected(factstudio("animate " + fig10 + " --actuation leg1 --sweep 0:9.3psi --frames 2 --exaggeration inf -o never"), "--exaggeration must be a positive number");
  // A sweep's values the scene cannot hold are rows that say why, never a number printed as inf.
  const Run sweep = factstudio("sweep " + fig3 + " --set 'constraints[*].diameter=1:1e308:5' -q");
  CHECK(sweep.out.find("inf") == std::string::npos);
  CHECK_THAT(sweep.out, Contains("lies outside the range this tool accepts"));
}

TEST_CASE("On a full disk nothing is left half-written, and the error is the system's", "[untrusted][output]") {
  testing::TempDir tmp;
  const std::string disk = tmp.file("disk");
  fs::create_directories(disk);
  // A 256 KiB file system of our own (the tests run as root, as CI does).
  REQUIRE(std::system(("mount -t tmpfs -o size=256k tmpfs " + disk).c_str()) == 0);
  struct Unmount {
    std::string at;
    ~Unmount() { (void)std::system(("umount " + at).c_str()); }
  } unmount{disk};
  std::ofstream(disk + "/filler", std::ios::binary) << std::string(200 << 10, 'x');
  // Once "PNG encoding failed"; and once a truncated factstudio-viewer.js with a raw
  // "filesystem error" (the viewer is larger than what is left).
  const std::string scene = tmp.write("robot.yaml", smallScene());
  const Run r = factstudio("render " + scene + " --size 640x480 --spp 1 -q -o " + disk + "/big.png");
  rejected(r, "No space left on device");
  const Run g = factstudio("figures --scenes " + tmp.file("") + " -o " + disk + "/gallery --size 32x24 --spp 1 -q");
  CHECK(g.exitCode == 2);
  CHECK_THAT(g.err, Contains("No space left on device"));
  for (const auto& e : fs::recursive_directory_iterator(disk)) {
    INFO(e.path().string());
    CHECK((e.path().filename() == "filler" || e.is_directory()));  // no part, no temporary
  }
}

TEST_CASE("figures into the folder that holds its scenes, and a scene too large to solve, are handled", "[untrusted][output]") {
  testing::TempDir tmp;
  // `figures --scenes p/scenes -o p` once failed every scene: each scene's copy is itself.
  tmp.write("p/scenes/robot.yaml", smallScene());
  const Run r = factstudio("figures --scenes " + tmp.file("p/scenes") + " -o " + tmp.file("p") + kQuick);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(testing::slurp(tmp.file("p/scenes/robot.yaml")) == smallScene());
  CHECK(fs::exists(tmp.file("p/robot-front.png")));
  // 20,001 legs: a located exit 2 at once, not hours of solving (10,000 legs once ended in exit 3).
  std::string many = smallScene();
  const std::string legs = "constraints:\n";
  std::string list;
  for (int i = 0; i < 20001; ++i) list += "  - {name: w" + std::to_string(i) + ", from: [" + std::to_string(i) + ", 0, 0], to: [" + std::to_string(i) + ", 0, 50], diameter: 1, material: wire}\n";
  many.replace(many.find(legs) + legs.size(), 0, list);
  rejected(factstudio("analyze " + tmp.write("many.yaml", many)), "many.yaml:6:3: constraints: a scene holds at most 20000 constraints (this one has 20004)");
}

TEST_CASE("Every writer replaces a planted link at its target with its file, and leaves what it pointed to", "[untrusted][output]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("robot.yaml", smallScene()), fig3 = source("scenes/fig3-three-wires.yaml");
  const std::string golden = source("tests/golden/fig3-three-wires-fig5b-afs.png");
  struct Writer {
    std::string target, command;
  };
  const std::vector<Writer> writers = {
      {"image.png", "render " + scene + kQuick + " -o TARGET"},
      {"figure.svg", "render " + scene + kQuick + " -o TARGET"},
      {"model.glb", "export " + scene + " -o TARGET"},
      {"sweep.csv", "sweep " + fig3 + " --set 'constraints[*].diameter=0.8:1.2:2' -q -o TARGET"},
      {"tolerance.json", "tolerance " + fig3 + " --tolerance 'constraints[*].diameter=±1%' --samples 4 --json -q -o TARGET"},
      {"heat.png", "diff " + golden + " " + golden + " --heatmap TARGET"},
      {"robot-out.yaml", "synthesize --rotation 'axis=1,0,0;point=0,0,25' --translation 0,0,1 --units mm -o TARGET"},
      {"csv/constraints.csv", "analyze " + scene + " --csv " + tmp.file("csv")},
      {"frames/frame-0000.png", "turntable " + scene + " --frames 2" + kQuick + " -o " + tmp.file("frames")},
  };
  fs::create_directories(tmp.file("csv"));
  fs::create_directories(tmp.file("frames"));
  for (const Writer& w : writers) {
    INFO(w.command);
    const std::string victim = tmp.write("victim-" + fs::path(w.target).filename().string(), "keep me\n");
    const std::string target = tmp.file(w.target);
    fs::create_symlink(victim, target);
    std::string cmd = w.command;
    if (const auto at = cmd.find("TARGET"); at != std::string::npos) cmd.replace(at, 6, target);
    const Run r = factstudio(cmd);
    INFO(r.err);
    CHECK(r.exitCode == 0);
    CHECK(testing::slurp(victim) == "keep me\n");
    CHECK_FALSE(fs::is_symlink(target));
    CHECK(fs::is_regular_file(target));
  }
}
