#pragma once
// Studies cut into parts for a cluster: `--shard K/N` makes a run do the K-th of N equal,
// contiguous blocks of its designs (or samples, or scenes) and write a part; `merge` joins
// the parts into exactly the output the run would have written whole. A part names its
// run by a digest of everything that decides the output, so parts of two different runs
// (another scene, seed or sample count) cannot be joined by mistake.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "app/output/report.h"

namespace app {

/// The part a shard of `figures` leaves in its output folder beside its images.
inline constexpr const char* kFiguresPartFile = "factstudio-part.json";

struct Shard {
  int k = 1, n = 1;
  bool given = false;  ///< --shard was given: write a part, even for 1/1
  /// The first and one past the last of `count` items in this shard's block.
  std::pair<std::size_t, std::size_t> range(std::size_t count) const;
};

/// Parses "K/N" (1 <= K <= N). Throws UnitError.
Shard parseShard(const std::string& text);

/// A stable 64-bit digest (FNV-1a) of `text`, as 16 hex digits.
std::string digestOf(const std::string& text);

/// The first line of a part file: `#factstudio-part ` and one JSON object with the command,
/// the shard, the run's digest and what the merge needs to know of the run (`run`).
struct PartHeader {
  std::string command;
  Shard shard;
  std::string digest;
  Json run;  ///< the command's own description of the run
};
std::string partHeaderLine(const PartHeader& h);

/// A whole part file: the header line, `body` (lines, each ending in a newline), and a last
/// line `#factstudio-part-end {"lines": N, "digest": D}` over the body, by which `merge`
/// knows a part that was cut short, had lines removed, repeated or changed, or was re-saved
/// with other line ends.
std::string partText(const PartHeader& h, const std::string& body);

/// A part read back: its header and the lines after it.
struct Part {
  std::string file;
  PartHeader header;
  std::vector<std::string> lines;
};

/// Reads part files and puts them in shard order, checking that they are every shard of
/// one run, each once, and that each is whole as written (its closing line). Throws
/// UnitError naming a file that is not a part, a damaged part (file:line), a part of
/// another run, and a missing or repeated shard.
std::vector<Part> readParts(const std::vector<std::string>& files);

/// Writes `text` to `path` (through a temporary file and a rename), or to standard output
/// when `path` is empty or "-".
void writeOutput(const std::string& path, const std::string& text);

/// Checks that `part` holds the rows of its shard's block of `total` items, in order: as
/// many lines as the block has, the i-th naming item first + i by `indexOf` (which returns
/// the index a line names, or throws). Throws UnitError naming the part and line.
void checkPartRows(const Part& part, std::size_t total, const std::function<std::size_t(const std::string&)>& indexOf);

/// A counter-based random number: the same (seed, stream, index) always gives the same
/// value in [0, 1), on every machine and in whatever order they are drawn (SplitMix64).
double uniform01(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

}  // namespace app
