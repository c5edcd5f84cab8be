#include "geometry/module.h"

#include <dlfcn.h>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

namespace geometry {

namespace fs = std::filesystem;

namespace {

// Where the modules are: $FACTSTUDIO_MODULE_DIR, else ../lib/factstudio from the
// executable (bin/ and lib/ side by side, installed or in the build tree), else, for a
// program that runs from inside the build tree it was compiled in (the fuzzers, deeper
// in it), that tree's lib/factstudio. An installed program never looks in the build tree.
std::vector<fs::path> moduleDirectories() {
  if (const char* dir = std::getenv("FACTSTUDIO_MODULE_DIR"); dir && *dir) return {dir};
  std::vector<fs::path> dirs;
  if (const fs::path prefix = installPrefix(); !prefix.empty()) dirs.push_back(prefix / "lib" / "factstudio");
#ifdef FACT_BUILD_DIR
  std::error_code exeError, buildError;
  const fs::path exe = fs::read_symlink("/proc/self/exe", exeError);
  const std::string build = fs::weakly_canonical(FACT_BUILD_DIR, buildError).string() + "/";
  if (!exeError && !buildError && exe.string().compare(0, build.size(), build) == 0) dirs.push_back(fs::path(FACT_BUILD_DIR) / "lib" / "factstudio");
#endif
  return dirs;
}

}  // namespace

fs::path installPrefix() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path().parent_path();
}

void* moduleSymbol(const std::string& name, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> opened;
  std::lock_guard<std::mutex> lock(mutex);
  void*& handle = opened[name];
  const std::string file = "lib" + name + ".so";
  if (!handle) {
    // Never closed: what it made (a tracer, say) may outlive any one caller.
    std::string tried;
    for (const fs::path& dir : moduleDirectories()) {
      std::error_code ec;
      if (!fs::exists(dir / file, ec)) {
        tried += (tried.empty() ? "" : ", ") + dir.string();
        continue;
      }
      handle = ::dlopen((dir / file).c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
      const char* why = ::dlerror();
      throw ModuleError("cannot load FACT Studio's module " + (dir / file).string() + " (" + (why ? why : "unknown error") + ")");
    }
    if (!handle)
      throw ModuleError("FACT Studio's module " + file + " is not in " + (tried.empty() ? std::string("any folder") : tried) +
                        " (FACTSTUDIO_MODULE_DIR names the folder that holds it)");
  }
  void* found = ::dlsym(handle, symbol);
  if (!found) throw ModuleError(file + " has no " + symbol + ": it belongs to another build of FACT Studio");
  return found;
}

}  // namespace geometry
