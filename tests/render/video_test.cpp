// Video through a pipe to ffmpeg: the frames as rendered, nothing left behind on failure.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>

#include "render/png.h"
#include "render/video.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

// A frame of one colour, with a white square that moves with k.
render::Image frame(int k) {
  render::Image img(64, 48);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool square = x >= 8 * k && x < 8 * k + 16 && y >= 16 && y < 32;
      img.at(x, y) = square ? render::Rgba{1, 1, 1, 1} : render::Rgba{0.5f, 0.05f, 0.02f, 1};
    }
  return img;
}

int entries(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// PATH with `dir` first, for the scope of a test; restored after.
struct PathFirst {
  std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  explicit PathFirst(const std::string& dir) { ::setenv("PATH", (dir + ":" + old).c_str(), 1); }
  ~PathFirst() { ::setenv("PATH", old.c_str(), 1); }
};

}  // namespace

TEST_CASE("VideoEncoder: raw frames piped to ffmpeg make a GIF with those frames", "[render][video]") {
  REQUIRE(render::ffmpegAvailable());  // tools/deps.sh installs it
  testing::TempDir tmp;
  {
    render::VideoEncoder video(tmp.file("v.gif"), 64, 48, 24.0);
    for (int k = 0; k < 5; ++k) video.add(frame(k));
    video.finish();
  }
  REQUIRE(fs::exists(tmp.file("v.gif")));
  CHECK(entries(tmp.file("")) == 1);  // no temporary or frame folder beside it
  // Frame 3 decoded again: the square where frame 3 drew it, the colour around it.
  const std::string cmd = "ffmpeg -nostdin -loglevel error -i " + tmp.file("v.gif") + " -vf 'select=eq(n\\,3)' -vframes 1 " + tmp.file("f3.png");
  REQUIRE(std::system(cmd.c_str()) == 0);
  const render::Png back = render::readPng(tmp.file("f3.png"));
  REQUIRE(back.width == 64);
  const auto px = [&](int x, int y, int c) { return int(back.rgba[static_cast<std::size_t>(4 * (y * 64 + x) + c)]); };
  CHECK(px(24 + 8, 24, 0) > 240);  // inside frame 3's square
  CHECK(px(4, 4, 0) > 150);        // the red around it...
  CHECK(px(4, 4, 1) < 100);
  CHECK(px(8 * 1 + 4, 24, 1) < 100);  // ...where frame 1's square was
}

TEST_CASE("VideoEncoder: an ffmpeg that stops, a wrong frame size, or no finish() leave no video", "[render][video][robust]") {
  REQUIRE(render::ffmpegAvailable());  // tools/deps.sh installs it
  testing::TempDir tmp;
  fs::create_directories(tmp.file("out"));
  {  // destroyed before finish(): ffmpeg is stopped, its temporary removed
    render::VideoEncoder video(tmp.file("out/a.mp4"), 64, 48, 24.0);
    video.add(frame(0));
  }
  CHECK(entries(tmp.file("out")) == 0);
  {
    render::VideoEncoder video(tmp.file("out/b.gif"), 64, 48, 24.0);
    CHECK_THROWS_WITH(video.add(render::Image(32, 32)), Catch::Matchers::Contains("b.gif") && Catch::Matchers::Contains("32x32"));
  }
  CHECK(entries(tmp.file("out")) == 0);
  // An ffmpeg that reads nothing and fails: the writes or the wait say so, naming the video.
  fs::create_directories(tmp.file("bin"));
  tmp.write("bin/ffmpeg", "#!/bin/sh\necho 'cannot encode' >&2\nexit 1\n");
  ::chmod(tmp.file("bin/ffmpeg").c_str(), 0755);
  {
    const PathFirst path(tmp.file("bin"));
    const auto encode = [&] {
      render::VideoEncoder video(tmp.file("out/c.gif"), 640, 480, 24.0);
      for (int k = 0; k < 20; ++k) video.add(render::Image(640, 480));
      video.finish();
    };
    CHECK_THROWS_WITH(encode(), Catch::Matchers::Contains("c.gif") && Catch::Matchers::Contains("ffmpeg"));
  }
  CHECK(entries(tmp.file("out")) == 0);
  CHECK(::waitpid(-1, nullptr, WNOHANG) <= 0);  // no child left unreaped
}
