#include "geometry/file_access.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>

namespace geometry {
namespace fs = std::filesystem;

namespace {

std::mutex gLock;
bool gRead = false;
std::string gConfinement;

std::string realFolder(const std::string& dir) {
  std::error_code ec;
  const fs::path real = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(real, ec)) throw ReadRefused(dir, "the confining folder is not a folder");
  return real.string();
}

// `path` with every link resolved as far as it exists: the place a read would really go.
fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) p = fs::absolute(path, ec).lexically_normal();
  return p;
}

bool inside(const fs::path& p, const std::string& dir) {
  if (dir.empty()) return true;
  const fs::path rel = p.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

std::string sizeText(std::uintmax_t bytes) {
  return bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

std::string fileKind(unsigned mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

void setReadConfinement(const std::string& dir) {
  std::string real = dir.empty() ? std::string() : realFolder(dir);
  const std::lock_guard<std::mutex> hold(gLock);
  gConfinement = std::move(real);
  gRead = true;
}

const std::string& readConfinement() {
  const std::lock_guard<std::mutex> hold(gLock);
  if (!gRead) {
    gRead = true;
    if (const char* env = std::getenv("FACTSTUDIO_CONFINE"); env && *env) gConfinement = realFolder(env);
  }
  return gConfinement;
}

bool readAllowed(const std::string& path, const std::string& within) {
  const fs::path p = resolved(path);
  return inside(p, readConfinement()) && (within.empty() || inside(p, resolved(within).string()));
}

std::string checkedReadPath(const std::string& path, const std::string& what, std::uintmax_t maxBytes, const std::string& within) {
  const fs::path p = resolved(path);
  // Outside first, and in the same words whether or not the file is there.
  if (const std::string& jail = readConfinement(); !inside(p, jail))
    throw ReadRefused(path, "will not read the " + what + ": it lies outside " + jail + ", the folder this run is confined to");
  if (const std::string folder = within.empty() ? std::string() : resolved(within).string(); !inside(p, folder))
    throw ReadRefused(path, "will not read the " + what + ": a file it names must lie inside " + folder);
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) throw ReadRefused(path, "cannot open the " + what + " (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw ReadRefused(path, "will not read the " + what + ": it is " + fileKind(st.st_mode) + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
    throw ReadRefused(path, "the " + what + " is " + sizeText(static_cast<std::uintmax_t>(st.st_size)) + ", over the limit of " + sizeText(maxBytes));
  return p.string();
}

std::string readFileChecked(const std::string& path, const std::string& what, std::uintmax_t maxBytes, const std::string& within) {
  const std::string real = checkedReadPath(path, what, maxBytes, within);
  // O_NONBLOCK: a FIFO swapped in after the check opens at once instead of waiting for a writer,
  // and is then refused by fstat.
  const int fd = ::open(real.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) throw ReadRefused(path, "cannot open the " + what + " (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ReadRefused(path, "will not read the " + what + ": it is not a regular file");
  }
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw ReadRefused(path, "cannot read the " + what + " (" + std::strerror(err) + ")");
    }
    if (n == 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
    if (bytes.size() > maxBytes) {  // it grew since the check
      ::close(fd);
      throw ReadRefused(path, "the " + what + " is over the limit of " + sizeText(maxBytes));
    }
  }
  ::close(fd);
  return bytes;
}

}  // namespace geometry
