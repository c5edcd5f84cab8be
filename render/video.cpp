#include "render/video.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <filesystem>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "render/output_file.h"
#include "render/png.h"

namespace render {

bool ffmpegAvailable() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

struct VideoEncoder::Impl {
  std::string output;
  int width, height;
  OutputFile file;
  pid_t child = -1;
  int input = -1;  // our end of ffmpeg's standard input

  Impl(const std::string& out, int w, int h, const std::string& ext) : output(out), width(w), height(h), file(out, ext) {}

  [[noreturn]] void fail(const std::string& why) const { throw ImageError(output + ": " + why); }

  // Waits for ffmpeg; true when it exited with status 0.
  bool reap() {
    if (child <= 0) return false;
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    child = -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
};

VideoEncoder::VideoEncoder(const std::string& output, int width, int height, double fps) {
  const std::string ext = std::filesystem::path(output).extension().string();
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba", "-video_size",
                                   std::to_string(width) + "x" + std::to_string(height), "-framerate", std::to_string(fps), "-i", "pipe:0"};
  if (ext == ".gif") {
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"});
  } else if (ext == ".mp4") {
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  } else {
    throw ImageError(output + ": unknown video format (use .mp4 or .gif, or a folder for PNG frames)");
  }
  impl_ = std::make_unique<Impl>(output, width, height, ext);
  impl_->file.closeStream();  // ffmpeg writes the temporary itself (it picks the format by the suffix)
  args.push_back(impl_->file.temporaryPath());

  // A socket, not a pipe: a write after ffmpeg has gone then fails with EPIPE (MSG_NOSIGNAL)
  // instead of raising SIGPIPE in the whole process.
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) impl_->fail(std::string("cannot start ffmpeg (") + std::strerror(errno) + ")");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // posix_spawn, not fork: no window in which the child still runs this process's signal
  // handlers (a stop request then would run them twice).
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_adddup2(&actions, fds[1], 0);
  ::posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  ::posix_spawnattr_init(&attributes);
  sigset_t all, none;
  sigfillset(&all);
  sigemptyset(&none);
  ::posix_spawnattr_setsigdefault(&attributes, &all);
  ::posix_spawnattr_setsigmask(&attributes, &none);
  ::posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, "ffmpeg", &actions, &attributes, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  ::posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    ::close(fds[0]), ::close(fds[1]);
    impl_->fail(std::string("cannot start ffmpeg (") + std::strerror(spawned) + ")");
  }
  ::close(fds[1]);
  ::shutdown(fds[0], SHUT_RD);
  impl_->child = pid;
  impl_->input = fds[0];
}

VideoEncoder::~VideoEncoder() {
  if (!impl_) return;
  if (impl_->input >= 0) ::close(impl_->input);
  if (impl_->child > 0) {
    ::kill(impl_->child, SIGTERM);
    impl_->reap();
  }
  // The OutputFile removes the uncommitted temporary.
}

void VideoEncoder::add(const Image& frame) {
  if (frame.width() != impl_->width || frame.height() != impl_->height)
    impl_->fail("frame of " + std::to_string(frame.width()) + "x" + std::to_string(frame.height()) + " in a video of " + std::to_string(impl_->width) +
                "x" + std::to_string(impl_->height));
  const std::vector<std::uint8_t> bytes = frame.toSrgb8();
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(impl_->input, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(impl_->input);
      impl_->input = -1;
      impl_->reap();
      impl_->fail("ffmpeg stopped before the frames were all sent (see its message above)");
    }
    sent += static_cast<std::size_t>(n);
  }
}

void VideoEncoder::finish() {
  ::close(impl_->input);
  impl_->input = -1;
  if (!impl_->reap()) impl_->fail("ffmpeg could not encode the frames");
  impl_->file.commit();
}

}  // namespace render
