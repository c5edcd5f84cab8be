#pragma once
// Runs the factstudio binary (its path comes from the build) and captures what it says.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <stdexcept>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "support/temp_dir.h"

namespace testing {

struct Run {
  int exitCode;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `factstudio ARGS` with standard input from `input` (none by default); stdout and stderr
/// captured. `environment` ("NAME=value ...") is set for that run only.
inline Run factstudio(const std::string& args, const std::string& environment = "", const std::string& input = "/dev/null") {
  TempDir tmp;
  const std::string cmd = (environment.empty() ? "" : "env " + environment + " ") + std::string(FACTSTUDIO_BIN) + " " + args + " >" + tmp.file("out") + " 2>" + tmp.file("err") + " <" + input;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(tmp.file("out")), slurp(tmp.file("err"))};
}

/// A user's mistake: exit 2, nothing on standard output, and `expected` in what it says.
inline void rejected(const Run& r, const std::string& expected) {
  INFO(r.err);
  CHECK(r.exitCode == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matchers::Contains(expected));
}

/// A file of the source tree.
inline std::string source(const std::string& rel) { return std::string(FACT_SOURCE_DIR) + "/" + rel; }

/// The text of a shipped scene (e.g. "scenes/fig3-three-wires.yaml") to write elsewhere:
/// its meshes, named relative to scenes/, named by their place in the source tree instead.
inline std::string shippedScene(const std::string& rel) {
  std::string text = slurp(source(rel));
  const std::string from = "../assets/", to = source("assets/");
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

// A shipped scene as the analysis reads it (`factstudio expand`: parameters evaluated,
// patterns unrolled), its mesh paths made absolute: the text to edit for a test that changes
// one leg of a scene that writes its legs as a pattern.
inline std::string literalScene(const std::string& rel) {
  const Run r = factstudio("expand " + source(rel));
  if (r.exitCode != 0) throw std::runtime_error("factstudio expand " + rel + ": " + r.err);
  std::string text = r.out;
  const std::string from = "../assets/", to = source("assets/");
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

}  // namespace testing
