// `factstudio watch` end to end: a real process on a copy of a scene, edited as a user
// would: move a leg, break a value, fix it, then Ctrl-C.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <fcntl.h>
#include <spawn.h>
#include <thread>

#include "app/watch/watch.h"
#include "support/cli_runner.h"

extern char** environ;

using Catch::Matchers::Contains;
using Json = nlohmann::json;

namespace {

// A child process that is interrupted and reaped however the test ends.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::string& log) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  bool alive() {
    int status = 0;
    return !reaped_ && ::waitpid(pid_, &status, WNOHANG) == 0;
  }
  /// Sends SIGINT and waits (up to `seconds`) for the exit; its exit code, or -1.
  int interrupt(double seconds) {
    ::kill(pid_, SIGINT);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// Polls `ready` every 20 ms for up to `seconds`.
bool waitFor(const std::function<bool()>& ready, double seconds = 30.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ready();
}

long statusVersion(const std::string& file) {
  std::smatch m;
  const std::string s = testing::slurp(file);
  static const std::regex re("version: ([0-9]+)");
  return std::regex_search(s, m, re) ? std::stol(m[1].str()) : -1;
}

// The version the page was written at (it reloads when status.js says another).
long pageVersion(const std::string& file) {
  std::smatch m;
  const std::string s = testing::slurp(file);
  static const std::regex re("version !== ([0-9]+)");
  return std::regex_search(s, m, re) ? std::stol(m[1].str()) : -2;
}

// The x of wire1's ground end in the last analysis written, or NaN before there is one.
double wire1X(const std::string& analysis) {
  try {
    return Json::parse(testing::slurp(analysis))["constraints"][0]["from"][0].get<double>();
  } catch (const std::exception&) {
    return std::nan("");
  }
}

void replaceInFile(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = testing::slurp(path);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  std::ofstream(path) << text;
}

}  // namespace

TEST_CASE("factstudio watch: a moved leg updates preview and report, a broken value shows on the page and the loop survives, Ctrl-C exits 0",
          "[cli][watch]") {
  testing::TempDir tmp;
  const std::string scene = tmp.file("robot.yaml"), out = tmp.file("out"), log = tmp.file("watch.log");
  tmp.write("robot.yaml", testing::shippedScene("scenes/fig3-three-wires.yaml"));
  Child watch({FACTSTUDIO_BIN, "watch", scene, "-o", out, "--size", "64x48", "--spp", "1", "--preview-size", "64x48", "--interval", "50"}, log);
  REQUIRE(watch.started());
  const std::string analysis = out + "/analysis.json", page = out + "/index.html", status = out + "/status.js", preview = out + "/preview.png";

  // First pass: the scene as shipped.
  REQUIRE(waitFor([&] { return wire1X(analysis) == 25.0 && std::filesystem::exists(preview); }));
  REQUIRE(waitFor([&] { return testing::slurp(page).find("Up to date") != std::string::npos; }));
  const std::string firstReport = testing::slurp(analysis);

  SECTION("the live page loads in headless Chromium with every image") {
    const std::string dom = tmp.file("dom.html");
    const std::string cmd = "chromium --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" + tmp.file("profile") +
                            " --virtual-time-budget=3000 --dump-dom file://" + page + " >" + dom + " 2>/dev/null </dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string html = testing::slurp(dom);
    CHECK_THAT(html, Contains("data-broken-images=\"0\""));
    CHECK_THAT(html, Contains("preview.png?v="));  // cache-busted, so a reload shows the new image
    CHECK(watch.interrupt(20.0) == 0);
  }
  SECTION("edit, break, fix, stop") {
    // Move the wires out by 2 mm (the radius they stand on): the report and the page show
    // the new numbers, and the preview is redrawn.
    const auto previewTime = std::filesystem::last_write_time(preview);
    REQUIRE(waitFor([&] { return statusVersion(status) == pageVersion(page); }));
    const long before = statusVersion(status);
    replaceInFile(scene, "r: 25 mm", "r: 27 mm");
    REQUIRE(waitFor([&] { return wire1X(analysis) == 27.0; }));
    CHECK(testing::slurp(analysis) != firstReport);
    REQUIRE(waitFor([&] { return testing::slurp(page).find("(27.0000, 0.0000, 0.0000)") != std::string::npos; }));
    CHECK(std::filesystem::last_write_time(preview) != previewTime);
    // status.js is written after the page (it is what tells an open page to reload).
    CHECK(waitFor([&] { return statusVersion(status) > before; }));

    // A broken value: the error, with file, line and field, on the page and on stderr; the
    // loop stays alive and the last good images and report stay.
    replaceInFile(scene, "wire: {diameter: 1,", "wire: {diameter: abc,");
    REQUIRE(waitFor([&] { return testing::slurp(page).find("class=\"error\"") != std::string::npos; }));
    const std::string html = testing::slurp(page);
    // The line of the wires' defaults in the shipped scene, where the broken diameter now is.
    const std::string shipped = testing::slurp(testing::source("scenes/fig3-three-wires.yaml"));
    const auto wireLine = 1 + std::count(shipped.begin(), shipped.begin() + static_cast<std::ptrdiff_t>(shipped.find("wire: {diameter")), '\n');
    CHECK_THAT(html, Contains("robot.yaml:" + std::to_string(wireLine) + ":") && Contains("constraints[0].diameter"));
    CHECK_THAT(html, Contains("from the last good version"));
    CHECK_THAT(testing::slurp(log), Contains("constraints[0].diameter"));
    // status.js follows the page, as above: wait for it rather than race it.
    CHECK(waitFor([&] { return testing::slurp(status).find("ok: false") != std::string::npos; }));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    CHECK(watch.alive());
    CHECK(std::filesystem::exists(preview));
    CHECK(wire1X(analysis) == 27.0);

    // Fixed: it recovers.
    replaceInFile(scene, "diameter: abc,", "diameter: 1.2,");
    REQUIRE(waitFor([&] { return testing::slurp(status).find("ok: true") != std::string::npos; }));
    REQUIRE(waitFor([&] { return testing::slurp(page).find("Up to date") != std::string::npos; }));
    CHECK(testing::slurp(page).find("class=\"error\"") == std::string::npos);
    CHECK(watch.alive());

    CHECK(watch.interrupt(20.0) == 0);
    CHECK_THAT(testing::slurp(log), Contains("watch: stopped"));
  }
}

TEST_CASE("watchScene: no save is lost, however soon after a pass it lands", "[watch]") {
  // Saves made the moment a pass finishes (or while it draws) each bring a new preview.
  testing::TempDir tmp;
  const std::string scene = tmp.file("robot.yaml");
  tmp.write("robot.yaml", testing::shippedScene("scenes/fig3-three-wires.yaml"));
  app::WatchOptions o;
  o.scenePath = scene;
  o.outDir = tmp.file("out");
  o.previewSize = "32x24";
  o.render.size = "32x24";
  o.render.spp = 1;
  o.render.quiet = true;
  o.pollMilliseconds = 10;
  std::atomic<bool> stop{false};
  std::thread loop([&] { app::watchScene(o, stop); });
  const std::string preview = o.outDir + "/preview.png", page = o.outDir + "/index.html";
  const bool started = waitFor([&] { return std::filesystem::exists(page) && testing::slurp(page).find("Up to date") != std::string::npos; });
  int redrawn = 0;
  for (int k = 0; started && k < 15; ++k) {
    if (k % 2 == 0) waitFor([&] { return testing::slurp(page).find("Up to date") != std::string::npos; });
    const auto before = std::filesystem::last_write_time(preview);
    std::ofstream(scene, std::ios::app) << "# save " << k << "\n";
    if (waitFor([&] {
          std::error_code ec;
          return std::filesystem::last_write_time(preview, ec) != before;
        }, 20.0))
      ++redrawn;
  }
  stop = true;
  loop.join();
  CHECK(started);
  CHECK(redrawn == 15);
}

TEST_CASE("factstudio watch: a removed output folder is made again, and the loop lives on", "[cli][watch][robust]") {
  testing::TempDir tmp;
  const std::string scene = tmp.file("robot.yaml"), out = tmp.file("out"), log = tmp.file("watch.log");
  tmp.write("robot.yaml", testing::shippedScene("scenes/fig3-three-wires.yaml"));
  Child watch({FACTSTUDIO_BIN, "watch", scene, "-o", out, "--no-ray", "--no-animations", "--preview-size", "64x48", "--interval", "50", "-q"}, log);
  REQUIRE(watch.started());
  const std::string analysis = out + "/analysis.json";
  REQUIRE(waitFor([&] { return wire1X(analysis) == 25.0; }));
  // Once watch died here (exit 3) on its next write.
  std::filesystem::remove_all(out);
  REQUIRE(waitFor([&] { return wire1X(analysis) == 25.0 && std::filesystem::exists(out + "/preview.png"); }));
  CHECK(watch.alive());
  CHECK(watch.interrupt(10.0) == 0);
}

TEST_CASE("factstudio watch: a scene that is not there fails at once with exit 2", "[cli][watch][robust]") {
  testing::TempDir tmp;
  const testing::Run r = testing::factstudio("watch " + tmp.file("nope.yaml") + " -o " + tmp.file("out") + " -q");
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Contains("nope.yaml") && Contains("no such scene file"));
  CHECK_FALSE(std::filesystem::exists(tmp.file("out")));
  CHECK(testing::factstudio("watch " + tmp.file("") + " -q").exitCode == 2);  // a folder is not a scene
}

TEST_CASE("factstudio watch: a save that truncates the file and then writes it gives no error", "[cli][watch][robust]") {
  testing::TempDir tmp;
  const std::string scene = tmp.file("robot.yaml"), out = tmp.file("out"), log = tmp.file("watch.log");
  tmp.write("robot.yaml", testing::shippedScene("scenes/fig3-three-wires.yaml"));
  Child watch({FACTSTUDIO_BIN, "watch", scene, "-o", out, "--no-ray", "--no-animations", "--preview-size", "64x48", "--interval", "50"}, log);
  REQUIRE(watch.started());
  const std::string analysis = out + "/analysis.json", page = out + "/index.html";
  REQUIRE(waitFor([&] { return wire1X(analysis) == 25.0 && testing::slurp(page).find("Up to date") != std::string::npos; }));
  // As some editors save: the file emptied, seen empty by the loop, then written whole.
  std::string text = testing::slurp(scene);
  text.replace(text.find("r: 25 mm"), 8, "r: 26 mm");
  { std::ofstream truncate(scene, std::ios::trunc); }
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  std::ofstream(scene) << text;
  REQUIRE(waitFor([&] { return wire1X(analysis) == 26.0 && testing::slurp(page).find("Up to date") != std::string::npos; }));
  CHECK(testing::slurp(page).find("class=\"error\"") == std::string::npos);
  CHECK(testing::slurp(log).find("empty") == std::string::npos);
  CHECK(watch.interrupt(10.0) == 0);
}

TEST_CASE("factstudio watch: images older than the scene are marked stale until they are redrawn", "[cli][watch]") {
  testing::TempDir tmp;
  const std::string scene = tmp.file("robot.yaml"), out = tmp.file("out"), log = tmp.file("watch.log");
  tmp.write("robot.yaml", testing::shippedScene("scenes/fig3-three-wires.yaml"));
  Child watch({FACTSTUDIO_BIN, "watch", scene, "-o", out, "--size", "240x180", "--spp", "8", "--no-animations", "--preview-size", "64x48", "--interval", "50", "-q"}, log);
  REQUIRE(watch.started());
  const std::string page = out + "/index.html";
  REQUIRE(waitFor([&] { return testing::slurp(page).find("Up to date") != std::string::npos; }));
  CHECK(testing::slurp(page).find("class=\"stale\"") == std::string::npos);
  // Each ray-traced view has its 3D view beside it, from the glTF written with it.
  CHECK_THAT(testing::slurp(page), Contains("<script src=\"factstudio-viewer.js") && Contains("data-model=\"view-fig3c-constraints.glb.js"));
  CHECK(std::filesystem::exists(out + "/view-fig3c-constraints.glb"));
  CHECK(std::filesystem::exists(out + "/factstudio-viewer.js"));
  replaceInFile(scene, "r: 25 mm", "r: 26 mm");
  // While the views are ray traced again, the last save's images carry the mark...
  REQUIRE(waitFor([&] { return testing::slurp(page).find("class=\"stale\"") != std::string::npos; }));
  const std::string during = testing::slurp(page);
  CHECK_THAT(during, Contains("Stale: drawn from an earlier save"));
  CHECK(during.find("<figure class=\"stale\"><p class=\"stale-mark\">Stale: drawn from an earlier save, being redrawn</p><a href=\"preview.png\"") == std::string::npos);  // the preview is new
  // ...and once everything is redrawn, none does.
  REQUIRE(waitFor([&] { return testing::slurp(page).find("Up to date") != std::string::npos; }));
  CHECK(testing::slurp(page).find("class=\"stale\"") == std::string::npos);
  CHECK(watch.interrupt(10.0) == 0);
}
