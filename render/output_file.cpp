#include "render/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <vector>

namespace render {
namespace fs = std::filesystem;

namespace {

std::string kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m) || S_ISBLK(m)) return "a device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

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

}  // namespace

void checkReplaceable(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // nothing there
  if (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode)) return;
  throw ImageError(path + ": will not replace it: it is " + kindOf(st.st_mode) + ", not a regular file");
}

OutputFile::OutputFile(const std::string& target, const std::string& suffix) : target_(target) {
  checkReplaceable(target);
  const fs::path t(target);
  removeStale(t);
  std::string pattern = (t.parent_path() / (temporaryPrefix(t) + "XXXXXX.part" + suffix)).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  // mkstemps: O_CREAT | O_EXCL with a random name, so it never opens through a link.
  const int fd = ::mkstemps(buf.data(), static_cast<int>(std::string(".part").size() + suffix.size()));
  if (fd < 0) throw ImageError(target + ": cannot write here (" + std::string(std::strerror(errno)) + ")");
  temp_ = buf.data();
  ::fchmod(fd, 0644);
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
    throw ImageError(path + ": write failed (" + std::string(std::strerror(errno)) + "); nothing was written there");
  out.commit();
}

}  // namespace render
