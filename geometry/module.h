#pragma once
// FACT Studio's loadable modules: the parts that pull in large libraries (Embree for ray
// tracing, assimp for mesh import) are shared objects opened at their first use, so that a
// command that never renders or imports never pays to load them. They live in
// lib/factstudio/ beside the bin/ of the executable, in the build tree as when installed.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace geometry {

class ModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The symbol `symbol` of module `name` (e.g. "factstudio_embree" for
/// libfactstudio_embree.so), opened once. Looks in $FACTSTUDIO_MODULE_DIR when it is set,
/// else in ../lib/factstudio/ from the running executable. Throws ModuleError naming what
/// was tried.
void* moduleSymbol(const std::string& name, const char* symbol);

/// The folder that holds the running executable's bin/ (an installation's prefix; the
/// build tree has the same layout, with app/ for bin/), where lib/factstudio and
/// share/factstudio are. Empty when the executable cannot be found.
std::filesystem::path installPrefix();

}  // namespace geometry
