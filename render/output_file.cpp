#include "render/output_file.h"

#include "geometry/file_access.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace render {
namespace fs = std::filesystem;

namespace {

// ".NAME." + six random characters + ".part" + suffix: the temporaries of NAME.
std::string temporaryPrefix(const fs::path& target) { return "." + target.filename().string() + "."; }

// Removes temporaries of `target` that a killed run left: older than a minute (a live
// writer's temporary lives for the moments it takes to write one file).
void removeStale(const fs::path& target) {
  std::error_code ec;
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = temporaryPrefix(target);
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0 || name.find(".part", prefix.size()) == std::string::npos) continue;
    std::error_code e2;
    const auto age = now - fs::last_write_time(it->path(), e2);
    if (!e2 && age > std::chrono::minutes(1) && fs::is_regular_file(fs::symlink_status(it->path(), e2))) fs::remove(it->path(), e2);
  }
}

// The mode of a new file under the process's umask. The umask is read from
// /proc/self/status, which leaves it unchanged; umask(2) itself can only be read by setting
// it, which would race with other threads creating files.
mode_t newFileMode() {
  static const mode_t mode = [] {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(0666 & ~std::stoul(line.substr(6), nullptr, 8));
    const mode_t mask = ::umask(022);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
  }();
  return mode;
}

std::string systemError(int err) { return std::strerror(err); }

// The folder checks of makeOutputFolder; with `make` false, a missing folder ends the walk
// (the write that follows then fails with the system's "No such file or directory").
void walkOutputFolder(const std::string& dir, bool make) {
  if (dir.empty()) return;
  std::error_code ec;
  const fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (ec) throw ImageError(dir + ": cannot make the output folder (" + ec.message() + ")");
  // Links are refused at the folder itself and at every folder between the working folder
  // and it: that is where a checkout's committed links live. Links above the working folder
  // (a home folder that is a link, /var/run) are the machine's, and are followed.
  const fs::path cwd = fs::current_path(ec);
  const fs::path inside = ec ? fs::path() : p.lexically_relative(cwd);
  const bool belowCwd = !inside.empty() && *inside.begin() != "..";
  const std::size_t checkedFrom = belowCwd ? std::distance(cwd.begin(), cwd.end()) : std::distance(p.begin(), p.end()) - 1;
  fs::path at;
  std::size_t index = 0;
  for (const fs::path& part : p) {
    at /= part;
    const bool checked = index++ >= checkedFrom;
    struct stat st {};
    if (::lstat(at.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) continue;
      if (S_ISLNK(st.st_mode) && !checked) {
        if (fs::is_directory(at, ec)) continue;
      } else if (S_ISLNK(st.st_mode)) {
        const fs::path real = fs::canonical(at, ec);
        throw ImageError(at.string() + ": will not write into a symbolic link" +
                         (ec ? std::string() : " (name the folder it points to, " + real.string() + ", if the output belongs there)"));
      }
      throw ImageError(at.string() + ": cannot make the output folder here: it is " + geometry::fileKind(st.st_mode));
    }
    if (!make) return;
    if (::mkdir(at.c_str(), 0777) != 0 && errno != EEXIST)
      throw ImageError(at.string() + ": cannot make the output folder (" + systemError(errno) + ")");
  }
}

}  // namespace

void makeOutputFolder(const std::string& dir) { walkOutputFolder(dir, true); }

void checkReplaceable(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // nothing there
  if (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode)) return;
  throw ImageError(path + ": will not replace it: it is " + geometry::fileKind(st.st_mode) + ", not a regular file");
}

OutputFile::OutputFile(const std::string& target, const std::string& suffix) : target_(target) {
  checkReplaceable(target);
  const fs::path t(target);
  walkOutputFolder(t.parent_path().string(), false);
  removeStale(t);
  std::string pattern = (t.parent_path() / (temporaryPrefix(t) + "XXXXXX.part" + suffix)).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  // mkstemps: O_CREAT | O_EXCL with a random name, so it never opens through a link.
  const int fd = ::mkstemps(buf.data(), static_cast<int>(std::string(".part").size() + suffix.size()));
  if (fd < 0) throw ImageError(target + ": cannot write here (" + std::string(std::strerror(errno)) + ")");
  temp_ = buf.data();
  ::fchmod(fd, newFileMode());
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    ::unlink(temp_.c_str());
    throw ImageError(target + ": cannot write here (" + std::string(std::strerror(errno)) + ")");
  }
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::closeStream() {
  if (file_ && std::fclose(file_) != 0) {
    file_ = nullptr;
    throw ImageError(target_ + ": write failed (" + std::string(std::strerror(errno)) + ")");
  }
  file_ = nullptr;
}

void OutputFile::commit() {
  if (file_) {
    const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
    const int err = errno;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) throw ImageError(target_ + ": write failed (" + std::string(std::strerror(ok ? errno : err)) + "); nothing was written there");
  }
  checkReplaceable(target_);  // again: something may have appeared there meanwhile
  if (::rename(temp_.c_str(), target_.c_str()) != 0)
    throw ImageError(target_ + ": cannot move the finished file into place (" + std::string(std::strerror(errno)) + ")");
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  OutputFile out(path);
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), out.stream()) != bytes.size())
    throw ImageError(path + ": write failed (" + systemError(errno) + "); nothing was written there");
  out.commit();
}

void copyFileAtomically(const std::string& source, const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(source, ec);
  if (ec || !fs::is_regular_file(st)) throw ImageError(source + ": cannot copy it: not a regular file");
  std::ifstream in(source, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ImageError(source + ": cannot read it (" + systemError(errno) + ")");
  writeFileAtomically(path, bytes);
}

}  // namespace render
