#include "app/shards.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/gallery.h"
#include "app/units.h"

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

std::vector<Part> readParts(const std::vector<std::string>& files) {
  if (files.empty()) throw UnitError("merge: no part files given");
  std::vector<Part> parts;
  for (const std::string& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw UnitError(file + ": cannot open this part file");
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
