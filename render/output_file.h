#pragma once
// Output files that are all there or not there. Every file FACT Studio writes goes first
// to a fresh temporary beside its target, created exclusively under an unpredictable name
// (so a link planted there cannot redirect the write), and is renamed onto the target only
// once it is complete. The policy at the target itself: nothing there, or a regular file,
// is replaced; a symbolic link is replaced by the file (what it pointed to is left alone);
// anything else (a FIFO, a device, a folder) is refused. Temporaries that a killed run
// left behind are removed by the next write of the same target. A file gets the mode the
// user's umask gives a new file (0666 less the umask), as `>` in the shell would.
//
// Folders are outputs too: a folder the program writes into is made by `makeOutputFolder`,
// which refuses a symbolic link there, so a link committed into a repository as
// `figures/scenes -> ~/.config` cannot send the scenes' copies somewhere else.

#include <cstdio>
#include <string>

#include "render/png.h"

namespace render {

/// One output file being written. Throws ImageError naming the target on any failure.
class OutputFile {
 public:
  /// `suffix` ends the temporary's name (".gif" for ffmpeg, which picks the format by it).
  explicit OutputFile(const std::string& target, const std::string& suffix = "");
  ~OutputFile();  ///< removes the temporary unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* stream() const { return file_; }
  const std::string& temporaryPath() const { return temp_; }
  /// Closes the stream without committing (for a writer that reopens the temporary by name).
  void closeStream();
  /// Checks every write reached the file, closes it and renames it onto the target.
  void commit();

 private:
  std::string target_, temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// `bytes` to `path`, whole or not at all.
void writeFileAtomically(const std::string& path, const std::string& bytes);

/// `source`'s bytes to `path`, whole or not at all: the copy of a scene or of the viewer.
/// `source` must be a regular file (a link to one is read; a device or FIFO is refused).
void copyFileAtomically(const std::string& source, const std::string& path);

/// Throws ImageError when `path` exists and is neither a regular file nor a symbolic link.
void checkReplaceable(const std::string& path);

/// Makes `dir` and its missing parents. Throws ImageError when `dir` itself, or a folder
/// between the working folder and `dir`, is a symbolic link (where a checkout's committed
/// links are) or not a folder, or when it cannot be made (with the system's reason:
/// "Permission denied", "No space left on device"). A command makes its output folder
/// with this before any folder inside it, so each is checked in turn.
void makeOutputFolder(const std::string& dir);

}  // namespace render
