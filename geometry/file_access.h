#pragma once
// Where a run may read. A scene may come from a stranger (a pull request, a CI job), so every
// file FACT Studio reads (scenes, meshes and the files a mesh refers to, point files, motion
// files, study parts) passes here first:
// - only regular files are read (a device, a FIFO or a folder is refused before it is opened,
//   so /dev/zero cannot fill memory and a FIFO cannot block), each up to a size cap;
// - a file that a read file refers to (a glTF's buffers and images, an OBJ's .mtl) must lie
//   inside the folder tree of the file that names it, links resolved;
// - under a confinement (`--confine DIR`, or FACTSTUDIO_CONFINE), every read of the run, links
//   resolved, must lie inside DIR, and a file outside it gets the same error whether or not
//   it exists, so a scene cannot probe the machine's files either.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace geometry {

/// A read that the rules above refuse, or that failed; the text names the file and why.
class ReadRefused : public std::runtime_error {
 public:
  ReadRefused(const std::string& path, const std::string& reason) : std::runtime_error(path + ": " + reason), path_(path), reason_(reason) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }  ///< without the path

 private:
  std::string path_, reason_;
};

/// What a file that is not a regular one is, from its st_mode: "a folder", "a FIFO",
/// "a device", "a socket".
std::string fileKind(unsigned mode);

/// The size caps, in bytes, of the files that are read whole as text.
inline constexpr std::uintmax_t kMaxTextFileBytes = 64u << 20;

/// Confines every later read of the process to `dir` (which must be a folder); "" lifts it.
/// Throws ReadRefused when `dir` is not a folder.
void setReadConfinement(const std::string& dir);
/// The confining folder, links resolved; "" when reads are not confined. At the first call
/// it is taken from FACTSTUDIO_CONFINE when set.
const std::string& readConfinement();

/// Checks that `path` may be read as `what` ("scene file", "mesh file"): inside the
/// confinement and, when `within` is not empty, inside that folder's tree; a regular file of
/// at most `maxBytes`. Returns its real path (links resolved). Throws ReadRefused.
std::string checkedReadPath(const std::string& path, const std::string& what, std::uintmax_t maxBytes, const std::string& within = "");

/// True when `path`, links resolved, lies inside the confinement and `within`'s tree; a
/// check that reveals nothing about whether the file exists.
bool readAllowed(const std::string& path, const std::string& within = "");

/// The bytes of `path`, read by the rules of checkedReadPath (opened without blocking, and
/// checked again on the open file).
std::string readFileChecked(const std::string& path, const std::string& what, std::uintmax_t maxBytes = kMaxTextFileBytes, const std::string& within = "");

}  // namespace geometry
