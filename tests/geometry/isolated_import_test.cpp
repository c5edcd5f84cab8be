// The importer's child process: what it sends back, and what becomes of a child that
// spins, dies or runs out of memory. These stand in for files assimp once hung or
// aborted on, whichever file does it next.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "geometry/isolated_import.h"
#include "geometry/mesh_import.h"

using Catch::Matchers::Contains;

namespace {

geometry::TriangleMesh twoTriangles() {
  geometry::TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5f}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  return m;
}

}  // namespace

TEST_CASE("importIsolated: the child's mesh comes back exactly", "[mesh][import][robust]") {
  const geometry::TriangleMesh sent = twoTriangles();
  const geometry::TriangleMesh got = geometry::importIsolated([&] { return sent; }, "parts.stl", {});
  REQUIRE(got.positions.size() == sent.positions.size());
  for (std::size_t i = 0; i < sent.positions.size(); ++i) CHECK(got.positions[i] == sent.positions[i]);
  CHECK(got.triangles == sent.triangles);
  // Larger than a pipe's buffer: the parent reads while the child writes.
  geometry::TriangleMesh big;
  for (std::uint32_t i = 0; i < 100000; ++i) {
    big.positions.emplace_back(float(i), float(i) * 0.5f, -float(i));
    if (i >= 2) big.triangles.push_back({i - 2, i - 1, i});
  }
  const geometry::TriangleMesh back = geometry::importIsolated([&] { return big; }, "big.stl", {});
  CHECK(back.positions.size() == big.positions.size());
  CHECK(back.positions.back() == big.positions.back());
  CHECK(back.triangles == big.triangles);
}

TEST_CASE("importIsolated: the importer's own errors keep their message", "[mesh][import][robust]") {
  CHECK_THROWS_WITH(geometry::importIsolated([]() -> geometry::TriangleMesh { throw geometry::MeshImportError("leg.ply: face 3 names vertex 9 of 4"); }, "leg.ply", {}),
                    Contains("leg.ply: face 3 names vertex 9 of 4"));
  CHECK_THROWS_WITH(geometry::importIsolated([]() -> geometry::TriangleMesh { throw std::runtime_error("odd"); }, "leg.ply", {}),
                    Contains("leg.ply") && Contains("odd"));
}

TEST_CASE("importIsolated: a spinning importer is stopped at its deadline", "[mesh][import][robust]") {
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(geometry::importIsolated(
                        []() -> geometry::TriangleMesh {
                          for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
                        },
                        "stuck.ply", {0.3, 1ull << 30}),
                    Contains("stuck.ply") && Contains("longer than 0.3 s") && Contains("FACTSTUDIO_MESH_TIMEOUT_S"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(30));  // not a timing claim: it did stop
}

TEST_CASE("importIsolated: an importer that aborts is an error for its file", "[mesh][import][robust]") {
  CHECK_THROWS_WITH(geometry::importIsolated([]() -> geometry::TriangleMesh { std::abort(); }, "assert.ply", {}),
                    Contains("assert.ply") && Contains("died") && Contains("signal 6"));
}

TEST_CASE("importIsolated: running out of memory in the importer is an error for its file", "[mesh][import][robust]") {
  CHECK_THROWS_WITH(geometry::importIsolated([]() -> geometry::TriangleMesh { throw std::bad_alloc(); }, "greedy.glb", {5.0, 1ull << 30}),
                    Contains("greedy.glb") && Contains("more than 1024 MiB"));
}
