// Bad input and hostile output, as a new user meets them: each case once made factstudio
// print NaN, exit 3 for the user's mistake, or report a lost write as success. Every user
// mistake is exit 2 with where it came from; a report that cannot be written whole is exit 3.
#include <catch2/catch.hpp>

#include <algorithm>

#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_runner.h"
#include "support/temp_dir.h"

using Catch::Matchers::Contains;
using testing::factstudio;
using testing::rejected;
using testing::Run;
using testing::source;

namespace {

// The Fig. 3 scene with `from` replaced by `to` (once).
std::string fig3With(const std::string& from, const std::string& to) {
  std::string s = testing::shippedScene("scenes/fig3-three-wires.yaml");
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

// "FILE:LINE:COL" of the first `needle` in the shipped Fig. 3 scene (line and column from 1),
// plus `shift` columns.
std::string fig3At(const std::string& file, const std::string& needle, int shift = 0) {
  const std::string s = testing::slurp(source("scenes/fig3-three-wires.yaml"));
  const auto at = s.find(needle);
  REQUIRE(at != std::string::npos);
  const auto lineStart = s.rfind('\n', at) + 1;
  const auto line = 1 + std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  return file + ":" + std::to_string(line) + ":" + std::to_string(at - lineStart + 1 + static_cast<std::size_t>(shift)) + ":";
}

}  // namespace

TEST_CASE("Numbers that are not finite or not physical are refused where they are read", "[robust]") {
  testing::TempDir tmp;
  rejected(factstudio("loads " + source("scenes/fig3-three-wires.yaml") + " --twist \"nan 0 0 0 0 1\""), "--twist: \"nan\" is not a finite number");
  rejected(factstudio("loads " + source("scenes/fig3-three-wires.yaml") + " --twist \"0 0 inf 0 0 1\""), "not a finite number");
  // A modulus of 1e-300 Pa once gave NaN and infinite twists with exit 0.
  rejected(factstudio("analyze " + tmp.write("soft.yaml", fig3With("E: 68 GPa", "E: 1e-300 Pa"))),
           fig3At("soft.yaml", "{E: 68 GPa", 4) + " materials.wire.E: Young's modulus must be at least 1 Pa");
  // A leg end at 1e200 was accepted, and the robot silently lost a DOF. Here the wires stand
  // on a circle of radius 1e200 mm: the error is at the `r` that places wire 1's base.
  rejected(factstudio("analyze " + tmp.write("far.yaml", fig3With("r: 25 mm", "r: 1e200 mm"))), fig3At("far.yaml", "from: [r", 7) + " constraints[0].from[0]");
  // A ten-million-digit number: a short message, not a 10 MB one.
  const Run huge = factstudio("analyze " + tmp.write("digits.yaml", fig3With("diameter: 1,", "diameter: " + std::string(10'000'000, '9') + ",")));
  CHECK(huge.exitCode == 2);
  CHECK(huge.err.size() < 1000);
  CHECK_THAT(huge.err, Contains(fig3At("digits.yaml", "diameter: 1,", 10)) && Contains("constraints[0].diameter"));
}

TEST_CASE("User mistakes in the YAML are exit 2 with file:line, never an internal error", "[robust]") {
  testing::TempDir tmp;
  // A complex key once gave "yaml-cpp: bad conversion" and exit 3.
  rejected(factstudio("analyze " + tmp.write("complex.yaml", "? {k: v}\n: 1\n" + testing::shippedScene("scenes/fig3-three-wires.yaml"))),
           "complex.yaml:1:3: a key must be plain text");
  // Latin-1 bytes in a name once killed the JSON writer (exit 3) and watch.
  rejected(factstudio("analyze " + tmp.write("latin1.yaml", fig3With("name: Three parallel wires", "name: Caf\xe9 wires")) + " --json"),
           "latin1.yaml:6:10: the scene file is not UTF-8 text");
  // Keys are unique: a second `name:` is a typo to point at, not a value to drop.
  rejected(factstudio("analyze " + tmp.write("twice.yaml", "name: first\n" + testing::shippedScene("scenes/fig3-three-wires.yaml"))), "twice.yaml:");
  CHECK_THAT(factstudio("analyze " + tmp.file("twice.yaml")).err, Contains("name: this key appears twice"));
}

TEST_CASE("A calibration table that starts above 0 psi is used within its range", "[robust][tca]") {
  // Once exit 3: "force 0 N lies outside the calibration table".
  testing::TempDir tmp;
  std::string s = testing::shippedScene("scenes/fig9-tca-hexapod.yaml");
  const std::string zero = "      - {pressure: 0 psi, force: 0}\n";
  REQUIRE(s.find(zero) != std::string::npos);
  s.replace(s.find(zero), zero.size(), "      - {pressure: 1 psi, force: 0.00002 lbf, blocked_force: 0.003 lbf}\n");
  const Run r = factstudio("analyze " + tmp.write("from1psi.yaml", s) + " --json");
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.err, !Contains("outside the calibration"));
}

TEST_CASE("points-twist names the file whose points are collinear", "[robust]") {
  testing::TempDir tmp;
  const std::string line = tmp.write("line.csv", "0,0,0\n1,0,0\n2,0,0\n");
  rejected(factstudio("points-twist --before " + source("scenes/measured/table3-0psi.csv") + " --after " + line), line + ": the three stage points are collinear");
}

TEST_CASE("A report that cannot be written whole is an error, not a success", "[robust]") {
  testing::TempDir tmp;
  for (const std::string flag : {" --json", ""}) {
    const std::string cmd = std::string(FACTSTUDIO_BIN) + " analyze " + source("scenes/fig3-three-wires.yaml") + flag + " >/dev/full 2>" + tmp.file("err");
    const int status = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 3);
    CHECK_THAT(testing::slurp(tmp.file("err")), Contains("could not write the report to standard output"));
  }
}

TEST_CASE("Output files are all there or not there, and never written through what stands at the target", "[robust][output]") {
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig3-three-wires.yaml");
  const std::string args = " --size 32x24 --spp 1 -q -o ";
  namespace fs = std::filesystem;
  // A FIFO or a device at the target is refused and left as it is (once replaced by a file).
  const std::string fifo = tmp.file("pipe.png");
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  rejected(factstudio("render " + scene + args + fifo), "will not replace it: it is a FIFO");
  CHECK(fs::is_fifo(fifo));
  // (render refuses /dev/null by its name, which does not end in .png; diff's heat map is a PNG too.)
  const std::string golden = source("tests/golden/fig3-three-wires-fig5b-afs.png");
  rejected(factstudio("diff " + golden + " " + golden + " --heatmap /dev/null"), "it is a device");
  fs::create_directory(tmp.file("folder.png"));
  rejected(factstudio("render " + scene + args + tmp.file("folder.png")), "it is a folder");
  // A symbolic link at the target is replaced by the image; what it pointed to is left alone.
  const std::string victim = tmp.write("victim.txt", "keep me\n"), link = tmp.file("link.png");
  fs::create_symlink(victim, link);
  REQUIRE(factstudio("render " + scene + args + link).exitCode == 0);
  CHECK(testing::slurp(victim) == "keep me\n");
  CHECK_FALSE(fs::is_symlink(link));
  CHECK(fs::is_regular_file(link));
  // A temporary left by a killed run long ago is cleaned up by the next write; nothing else is left beside the target.
  const std::string stale = tmp.file(".out.png.ABCDEF.part");
  std::ofstream(stale) << "half an image";
  fs::last_write_time(stale, fs::file_time_type::clock::now() - std::chrono::hours(1));
  REQUIRE(factstudio("render " + scene + args + tmp.file("out.png")).exitCode == 0);
  CHECK_FALSE(fs::exists(stale));
  for (const auto& e : fs::directory_iterator(tmp.file("")))
    CHECK(e.path().filename().string().find(".part") == std::string::npos);
}

TEST_CASE("A render killed part way leaves nothing at its target", "[robust][output]") {
  testing::TempDir tmp;
  const std::string out = tmp.file("big.png");
  const std::string cmd = std::string(FACTSTUDIO_BIN) + " render " + source("scenes/fig3-three-wires.yaml") + " --size 1600x1200 --spp 64 -q -o " + out +
                          " >/dev/null 2>&1 & pid=$!; sleep 0.5; kill -9 $pid; wait $pid 2>/dev/null; true";
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("An ill-conditioned stiffness is reported as such", "[robust]") {
  testing::TempDir tmp;
  // Fig. 3 with wires 1e5 times thinner (10 nm): axial stiffness over bending 1e10 times larger.
  std::string s = testing::shippedScene("scenes/fig3-three-wires.yaml");
  for (std::size_t at = s.find("diameter: 1,"); at != std::string::npos; at = s.find("diameter: 1,", at)) s.replace(at, 12, "diameter: 0.00001,");
  // Without its actuation and views, whose solves so thin a robot rightly refuses.
  s.erase(s.find("actuation:"));
  const Run text = factstudio("analyze " + tmp.write("thin.yaml", s));
  CHECK(text.exitCode == 0);
  CHECK_THAT(text.out, Contains("K_TW is ill-conditioned"));
  const Run plain = factstudio("analyze " + source("scenes/fig3-three-wires.yaml"));
  CHECK_THAT(plain.out, !Contains("ill-conditioned"));
  const Run json = factstudio("analyze " + tmp.file("thin.yaml") + " --json");
  CHECK_THAT(json.out, Contains("\"ill_conditioned\": true"));
}

TEST_CASE("A render that cannot start its threads renders on the threads it has", "[robust][threads]") {
  // Once "terminate called without an active exception". A stack limit of 100 GB makes every
  // new thread's stack unobtainable, so no worker starts: the main thread renders alone, and
  // the image is the one four threads make.
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig3-three-wires.yaml"), alone = tmp.file("alone.png"), four = tmp.file("four.png");
  const std::string args = " --size 96x72 --spp 2 --threads 4 -q -o ";
  const std::string starved = "ulimit -s 100000000 && " + std::string(FACTSTUDIO_BIN) + " render " + scene + args + alone;
  const int status = std::system(("bash -c '" + starved + "' 2>" + tmp.file("err.txt")).c_str());
  INFO(testing::slurp(tmp.file("err.txt")));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  REQUIRE(factstudio("render " + scene + args + four).exitCode == 0);
  CHECK(testing::slurp(alone) == testing::slurp(four));
}
