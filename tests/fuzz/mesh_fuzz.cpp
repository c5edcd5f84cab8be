// Fuzz harness: mesh import (assimp and the checks around it) for every format a scene
// may name. The first byte picks the format; the rest is the file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "fuzz_input.h"
#include "geometry/mesh_import.h"

// Under libFuzzer the importer runs in this process (FACTSTUDIO_MESH_TIMEOUT_S=0): the
// coverage of a child process would be lost. The replay of kept inputs, which does not call
// this, goes through the child process as factstudio does.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("FACTSTUDIO_MESH_TIMEOUT_S", "0", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  static const char* kFormats[] = {".stl", ".obj", ".ply", ".gltf", ".glb"};
  static const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string path = dir + "/fact-fuzz-mesh-" + std::to_string(::getpid()) + kFormats[data[0] % 5];
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  }
  fuzzing::run<geometry::MeshImportError>([&] { geometry::importMesh(path, 1.0); });
  std::remove(path.c_str());
  return 0;
}
