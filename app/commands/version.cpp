// factstudio version (and --version, -V): FACT Studio's version and the libraries it was
// built with, for bug reports and for papers' methods sections.

#include <iostream>
#include <string>

#include "app/commands/build_info.h"
#include "app/commands/command.h"
#include "app/commands/table.h"

namespace app::commands {

std::string versionText() {
  std::string text = std::string("factstudio ") + build::kVersion + "\nbuilt with:\n";
  for (const auto& lib : build::kLibraries) text += std::string("  ") + lib[0] + " " + lib[1] + "\n";
  return text;
}

Command versionCommand() {
  return {"version",
          "print the version of FACT Studio and of the libraries it was built with (as --version)",
          {{"factstudio version", "factstudio 0.2.0, then Eigen, Embree, assimp, CGAL, ... with their versions"}},
          "",
          [](CLI::App&) {
            return []() {
              std::cout << versionText();
              return 0;
            };
          }};
}

}  // namespace app::commands
