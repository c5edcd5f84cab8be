#include "app/studies/shards.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/output/gallery.h"
#include "app/scene/units.h"
#include "geometry/file_access.h"

namespace app {

namespace {
const std::string kPartMark = "#factstudio-part ";

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
}  // namespace

std::pair<std::size_t, std::size_t> Shard::range(std::size_t count) const {
  const auto K = static_cast<std::size_t>(k), N = static_cast<std::size_t>(n);
  return {count * (K - 1) / N, count * K / N};
}

Shard parseShard(const std::string& text) {
  const auto bad = [&](const std::string& why) { return UnitError("--shard " + text + ": " + why); };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad("expected K/N, e.g. 3/8 for the third of eight parts");
  const auto whole = [&](const std::string& t, const char* what) {
    if (t.empty() || t.size() > 6 || t.find_first_not_of("0123456789") != std::string::npos)
      throw bad(std::string(what) + " \"" + t + "\" is not a whole number from 1 to 999999");
    return std::stoi(t);
  };
  Shard s;
  s.k = whole(text.substr(0, slash), "K");
  s.n = whole(text.substr(slash + 1), "N");
  s.given = true;
  if (s.n < 1) throw bad("N must be at least 1");
  if (s.k < 1 || s.k > s.n) throw bad(fmt::format("K must be from 1 to N = {}, not {}", s.n, s.k));
  return s;
}

std::string digestOf(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

std::string partHeaderLine(const PartHeader& h) {
  const Json j{{"command", h.command}, {"shard", Json::array({h.shard.k, h.shard.n})}, {"digest", h.digest}, {"run", h.run}};
  return kPartMark + j.dump() + "\n";
}

namespace {
// A part holds a block of a study's rows: far more than a scene, and still read whole.
constexpr std::uintmax_t kMaxPartBytes = 1ull << 30;

const std::string kPartEndMark = "#factstudio-part-end ";

// The closing line's check of a part's text: whole lines, unchanged, none missing or added.
void checkWhole(const std::string& file, const std::string& text) {
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw UnitError(fmt::format("{}:{}: the part holds a NUL byte: it is damaged; write it again with its --shard", file, 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n')));
  if (const auto cr = text.find('\r'); cr != std::string::npos)
    throw UnitError(fmt::format("{}:{}: the part has CRLF line ends: it was changed since it was written (parts end lines with LF only)", file,
                                1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(cr), '\n')));
  if (text.empty() || text.back() != '\n') throw UnitError(file + ": the part ends in the middle of a line: it was cut short; write it again with its --shard");
  const std::size_t lastStart = text.rfind('\n', text.size() - 2) + 1;  // 0 when there is one line
  const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  if (text.compare(lastStart, kPartEndMark.size(), kPartEndMark) != 0)
    throw UnitError(fmt::format("{}:{}: the part has no closing line (\"{}{{...}}\"): it was cut short; write it again with its --shard", file, lines, kPartEndMark));
  const std::size_t bodyStart = text.find('\n') + 1;
  const std::string body = bodyStart <= lastStart ? text.substr(bodyStart, lastStart - bodyStart) : std::string();
  std::size_t declared = 0;
  std::string digest;
  try {
    const Json end = Json::parse(text.substr(lastStart + kPartEndMark.size()));
    declared = end.at("lines").get<std::size_t>();
    digest = end.at("digest").get<std::string>();
  } catch (const Json::exception& e) {
    throw UnitError(fmt::format("{}:{}: the part's closing line is damaged ({})", file, lines, e.what()));
  }
  const auto bodyLines = static_cast<std::size_t>(std::count(body.begin(), body.end(), '\n'));
  if (bodyLines != declared)
    throw UnitError(fmt::format("{}: the part holds {} lines between its header and its closing line, which says {}: lines were removed or added", file, bodyLines, declared));
  if (digestOf(body) != digest) throw UnitError(file + ": the part's lines are not the ones it was written with (their digest differs): a line was changed");
}
}  // namespace

std::string partText(const PartHeader& h, const std::string& body) {
  const auto lines = static_cast<std::size_t>(std::count(body.begin(), body.end(), '\n'));
  return partHeaderLine(h) + body + kPartEndMark + Json{{"lines", lines}, {"digest", digestOf(body)}}.dump() + "\n";
}

void checkPartRows(const Part& part, std::size_t total, const std::function<std::size_t(const std::string&)>& indexOf) {
  const auto [first, last] = part.header.shard.range(total);
  if (part.lines.size() != last - first)
    throw UnitError(fmt::format("{}: part {}/{} of {} holds {} rows, but its block has {} (items {} to {})", part.file, part.header.shard.k, part.header.shard.n, total,
                                part.lines.size(), last - first, first, last - 1));
  for (std::size_t i = 0; i < part.lines.size(); ++i) {
    std::size_t named = 0;
    try {
      named = indexOf(part.lines[i]);
    } catch (const std::exception&) {
      throw UnitError(fmt::format("{}:{}: the row does not say which item it is", part.file, i + 2));
    }
    if (named != first + i)
      throw UnitError(fmt::format("{}:{}: the row is of item {}, but item {} belongs here: it was moved or copied from another part", part.file, i + 2, named, first + i));
  }
}

std::vector<Part> readParts(const std::vector<std::string>& files) {
  if (files.empty()) throw UnitError("merge: no part files given");
  std::vector<Part> parts;
  for (const std::string& file : files) {
    std::istringstream in;
    try {
      in.str(geometry::readFileChecked(file, "part file", kMaxPartBytes));
    } catch (const geometry::ReadRefused& e) {
      throw UnitError(e.what());
    }
    const bool isPart = in.str().rfind(kPartMark, 0) == 0;
    if (isPart) checkWhole(file, in.str());
    Part p;
    p.file = file;
    std::string line;
    if (!std::getline(in, line) || line.rfind(kPartMark, 0) != 0)
      throw UnitError(file + ":1: not a part file: it does not start with \"" + kPartMark + "{...}\" (write parts with --shard K/N)");
    try {
      const Json j = Json::parse(line.substr(kPartMark.size()));
      p.header.command = j.at("command").get<std::string>();
      p.header.shard.k = j.at("shard").at(0).get<int>();
      p.header.shard.n = j.at("shard").at(1).get<int>();
      p.header.shard.given = true;
      p.header.digest = j.at("digest").get<std::string>();
      p.header.run = j.at("run");
    } catch (const Json::exception& e) {
      throw UnitError(file + ":1: the part's header is damaged (" + std::string(e.what()) + ")");
    }
    if (p.header.shard.n < 1 || p.header.shard.k < 1 || p.header.shard.k > p.header.shard.n)
      throw UnitError(fmt::format("{}:1: the part's header says shard {}/{}, which is not one", file, p.header.shard.k, p.header.shard.n));
    while (std::getline(in, line)) p.lines.push_back(line);
    p.lines.pop_back();  // the closing line, checked above
    if (in.bad()) throw UnitError(file + ": cannot read this part file");
    parts.push_back(std::move(p));
  }
  const PartHeader& first = parts.front().header;
  std::map<int, const Part*> byShard;
  for (const Part& p : parts) {
    const PartHeader& h = p.header;
    if (h.command != first.command || h.digest != first.digest || h.shard.n != first.shard.n)
      throw UnitError(fmt::format("{} is part {}/{} of a {} run ({}), but {} is part {}/{} of a {} run ({}): parts of different runs cannot be merged",
                                  p.file, h.shard.k, h.shard.n, h.command, h.digest, parts.front().file, first.shard.k, first.shard.n, first.command,
                                  first.digest));
    if (const auto it = byShard.find(h.shard.k); it != byShard.end())
      throw UnitError(fmt::format("part {}/{} is given twice: {} and {}", h.shard.k, h.shard.n, it->second->file, p.file));
    byShard[h.shard.k] = &p;
  }
  std::string missing;
  for (int k = 1; k <= first.shard.n; ++k)
    if (!byShard.count(k)) missing += (missing.empty() ? "" : ", ") + fmt::format("{}/{}", k, first.shard.n);
  if (!missing.empty()) throw UnitError("merge: missing part" + std::string(missing.find(',') == std::string::npos ? " " : "s ") + missing + " of this run");
  std::vector<Part> ordered;
  for (const auto& [k, p] : byShard) ordered.push_back(*p);
  return ordered;
}

void writeOutput(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw std::runtime_error("could not write to standard output (" + std::string(std::strerror(errno)) + ")");
    return;
  }
  writeFileAtomically(path, text);
}

double uniform01(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t x = splitmix(splitmix(splitmix(seed) ^ stream) ^ index);
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

}  // namespace app
