#include "geometry/isolated_import.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <new>

#include "geometry/mesh_import.h"

namespace geometry {

namespace {

// What the child writes: a status byte, then the mesh (counts, positions, triangles) or a
// message.
enum class Status : char { kMesh = 'M', kUserError = 'E', kOutOfMemory = 'O', kOther = 'X' };

void writeAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) ::_exit(1);
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

void sendMessage(int fd, Status s, const std::string& message) {
  writeAll(fd, &s, 1);
  writeAll(fd, message.data(), message.size());
}

// Sanitizers reserve terabytes of address space up front: a limit on it would stop them.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCanLimitAddressSpace = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kCanLimitAddressSpace = false;
#else
constexpr bool kCanLimitAddressSpace = true;
#endif
#else
constexpr bool kCanLimitAddressSpace = true;
#endif

void limitMemory(unsigned long long extra) {
  if (!kCanLimitAddressSpace) return;
  // The child starts as a copy of the parent: the limit is what it has now plus `extra`.
  unsigned long long pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  const rlim_t limit = static_cast<rlim_t>(pages * static_cast<unsigned long long>(::sysconf(_SC_PAGESIZE)) + extra);
  const rlimit r{limit, limit};
  ::setrlimit(RLIMIT_AS, &r);
}

[[noreturn]] void runChild(int fd, const std::function<TriangleMesh()>& import, const IsolationLimits& limits) {
  // The parent's handlers are not the child's: a crash or a Ctrl-C ends the child plainly,
  // and the parent reads that from its exit status.
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGINT, SIGTERM}) std::signal(sig, SIG_DFL);
  limitMemory(limits.memoryBytes);
  try {
    const TriangleMesh mesh = import();
    const Status s = Status::kMesh;
    const std::uint64_t counts[2] = {mesh.positions.size(), mesh.triangles.size()};
    writeAll(fd, &s, 1);
    writeAll(fd, counts, sizeof counts);
    writeAll(fd, mesh.positions.data(), mesh.positions.size() * sizeof(mesh.positions[0]));
    writeAll(fd, mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]));
  } catch (const MeshImportError& e) {
    sendMessage(fd, Status::kUserError, e.what());
  } catch (const std::bad_alloc&) {
    sendMessage(fd, Status::kOutOfMemory, "");
  } catch (const std::exception& e) {
    sendMessage(fd, Status::kOther, e.what());
  } catch (...) {
    sendMessage(fd, Status::kOther, "an unknown exception");
  }
  ::close(fd);
  ::_exit(0);  // no atexit handlers or destructors of the parent's state in the child
}

std::string describeSignal(int sig) {
  const char* name = ::strsignal(sig);
  return "signal " + std::to_string(sig) + (name ? std::string(", ") + name : std::string());
}

}  // namespace

TriangleMesh importIsolated(const std::function<TriangleMesh()>& import, const std::string& file, const IsolationLimits& limits) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("cannot create a pipe for the mesh importer: " + std::string(std::strerror(errno)));
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error("cannot start the mesh importer: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], import, limits);
  }
  ::close(fds[1]);
  std::string reply;
  bool timedOut = false;
  for (char buffer[1 << 16];;) {
    const double left = limits.seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (left <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::ceil(std::min(left, 3600.0) * 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline is checked above
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    reply.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  char secs[32];
  std::snprintf(secs, sizeof secs, "%g", limits.seconds);
  if (timedOut)
    throw MeshImportError(file + ": cannot read the mesh (the importer took longer than " + std::string(secs) + " s; FACTSTUDIO_MESH_TIMEOUT_S sets the limit)");
  if (WIFSIGNALED(status)) throw MeshImportError(file + ": cannot read the mesh (the importer died on it: " + describeSignal(WTERMSIG(status)) + ")");
  if (reply.empty()) throw MeshImportError(file + ": cannot read the mesh (the importer stopped without an answer)");
  const auto kind = static_cast<Status>(reply[0]);
  const std::string message = reply.substr(1);
  switch (kind) {
    case Status::kUserError: throw MeshImportError(message);
    case Status::kOutOfMemory:
      throw MeshImportError(file + ": cannot read the mesh (the importer needed more than " + std::to_string(limits.memoryBytes >> 20) + " MiB of memory)");
    case Status::kOther: throw MeshImportError(file + ": cannot read the mesh (" + message + ")");
    case Status::kMesh: break;
    default: throw std::logic_error("the mesh importer's reply is garbled");
  }
  std::uint64_t counts[2];
  if (reply.size() < 1 + sizeof counts) throw std::logic_error("the mesh importer's reply is cut short");
  std::memcpy(counts, reply.data() + 1, sizeof counts);
  TriangleMesh mesh;
  const std::size_t positionBytes = counts[0] * sizeof(Point3), triangleBytes = counts[1] * sizeof(mesh.triangles[0]);
  if (reply.size() != 1 + sizeof counts + positionBytes + triangleBytes) throw std::logic_error("the mesh importer's reply has the wrong size");
  mesh.positions.resize(counts[0]);
  mesh.triangles.resize(counts[1]);
  std::memcpy(static_cast<void*>(mesh.positions.data()), reply.data() + 1 + sizeof counts, positionBytes);
  std::memcpy(static_cast<void*>(mesh.triangles.data()), reply.data() + 1 + sizeof counts + positionBytes, triangleBytes);
  return mesh;
}

}  // namespace geometry
