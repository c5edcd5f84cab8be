#pragma once
// `factstudio sweep`: a design of experiments over scene values, one row per design.
// Each `--set PATH=a:b:n` is a factor: n values evenly from a to b (a grid of every
// combination, the first factor slowest), or with `random` designs, values drawn uniformly
// from [a, b], each design from its own counter-based stream so that any block of designs
// can be computed alone (a shard) and come out the same.

#include <cstdint>
#include <string>
#include <vector>

#include "app/output/render_jobs.h"
#include "app/studies/shards.h"
#include "app/studies/study.h"

namespace app {

struct SweepFactor {
  std::string pattern;  ///< a scene path, wildcards allowed
  double from = 0.0, to = 0.0;
  int count = 0;  ///< n; 0: not given (random designs)
  std::string unit;  ///< as written after the values; empty: the scene's unit
  /// The value of step k of n, exactly from at k = 0 and exactly to at k = n - 1.
  double at(int k) const;
};

/// Whether a `--set` value is a range ("a:b:n", "a:b") rather than one value.
bool isRange(const std::string& value);
/// Parses "PATH=a:b:n" (with `random`, "PATH=a:b"). Throws UnitError: n < 1, a bound that
/// is not a number, bounds in different units.
SweepFactor parseSweepFactor(const std::string& text, bool random);

struct SweepOptions {
  std::vector<SweepFactor> factors;
  std::size_t random = 0;  ///< > 0: this many random designs instead of the grid
  std::uint64_t seed = 1;
  std::string format = "csv";  ///< csv or jsonl
  int threads = 0;
  bool quiet = false;
};

class Sweep {
 public:
  /// Checks every factor's path against the scene (UnitError names a path it lacks).
  Sweep(const Study& study, SweepOptions options);
  std::size_t size() const;
  /// Design i's overrides: one per factor.
  std::vector<SceneOverride> design(std::size_t i) const;
  /// The CSV column line ("" for JSON lines).
  std::string header() const;
  /// The rows of designs [first, last), each ending in a newline.
  std::string rows(std::size_t first, std::size_t last, std::size_t* failed = nullptr) const;
  /// What decides the output, for a part's digest and header.
  Json describe() const;

 private:
  std::string row(std::size_t i, const DesignOutcome& d) const;
  const Study& study_;
  SweepOptions options_;
  std::vector<std::string> motions_;
};

/// Figures of designs [first, last): `view` (the scene's first view when empty) of each
/// design, drawn as `ro` says, into `dir`/design-NNNNNN.png, and with `gallery` an
/// index.html listing them with their inputs. A design that cannot be read or analysed gets
/// no image; the gallery says why.
void writeSweepFigures(const Study& study, const Sweep& sweep, std::size_t first, std::size_t last, const std::string& view, const RenderOptions& ro,
                       const std::string& dir, bool gallery);

/// The output of the whole run from its parts, in order (merge).
std::string mergeSweep(const std::vector<Part>& parts);

}  // namespace app
