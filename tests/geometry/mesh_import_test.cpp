// Mesh import: every format the figures accept, built here byte by byte, plus corrupt and
// missing files.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "geometry/mesh_import.h"
#include "support/temp_dir.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// One triangle (0,0,0), (1,0,0), (0,1,0): 36 bytes of positions, 6 of indices, 2 of padding.
std::string triangleBuffer() {
  std::string b;
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(b, f);
  for (int i : {0, 1, 2}) put(b, static_cast<std::uint16_t>(i));
  put(b, std::uint16_t(0));
  return b;
}

// Two nodes, "stage" lifted by 5 along z and "leg", each with the triangle.
std::string gltfJson(const std::string& bufferEntry) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
"nodes":[{"name":"stage","mesh":0,"translation":[0,0,5]},{"name":"leg","mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"buffers":[)" + bufferEntry + R"(],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
}

std::string glb() {
  std::string json = gltfJson(R"({"byteLength":44})");
  while (json.size() % 4) json += ' ';
  const std::string bin = triangleBuffer();
  std::string out;
  put(out, std::uint32_t(0x46546C67));  // "glTF"
  put(out, std::uint32_t(2));
  put(out, std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  put(out, std::uint32_t(json.size()));
  put(out, std::uint32_t(0x4E4F534A));  // "JSON"
  out += json;
  put(out, std::uint32_t(bin.size()));
  put(out, std::uint32_t(0x004E4942));  // "BIN\0"
  out += bin;
  return out;
}

std::string binaryStl() {
  std::string s(80, ' ');
  put(s, std::uint32_t(1));
  for (float f : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(s, f);
  put(s, std::uint16_t(0));
  return s;
}

void checkTriangle(const geometry::TriangleMesh& m, double scale, double z = 0.0) {
  REQUIRE(m.triangles.size() == 1);
  float maxX = 0, maxZ = -1e9f;
  for (const auto& p : m.positions) {
    maxX = std::max(maxX, p.x());
    maxZ = std::max(maxZ, p.z());
  }
  CHECK_THAT(maxX, WithinAbs(scale, 1e-6));
  CHECK_THAT(maxZ, WithinAbs(z * scale, 1e-6));
}

}  // namespace

TEST_CASE("importMesh: STL (ASCII and binary), OBJ, PLY, glTF and GLB", "[mesh][import]") {
  testing::TempDir tmp;
  const auto file = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(tmp.file(name), std::ios::binary) << bytes;
    return tmp.file(name);
  };
  SECTION("ASCII STL") {
    checkTriangle(geometry::importMesh(file("t.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n")), 1.0);
  }
  SECTION("binary STL, scaled from mm to m") { checkTriangle(geometry::importMesh(file("b.stl", binaryStl()), 1e-3), 1e-3); }
  SECTION("OBJ") { checkTriangle(geometry::importMesh(file("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")), 1.0); }
  SECTION("PLY") {
    checkTriangle(geometry::importMesh(file("t.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
                  1.0);
  }
  SECTION("glTF with an embedded buffer, one named node") {
    const std::string path = file("robot.gltf", gltfJson(R"({"byteLength":44,"uri":"data:application/octet-stream;base64,)" + base64(triangleBuffer()) + R"("})"));
    checkTriangle(geometry::importMesh(path + "#stage"), 1.0, 5.0);  // the node's transform applies
    checkTriangle(geometry::importMesh(path + "#leg"), 1.0, 0.0);
    CHECK(geometry::importMesh(path).triangles.size() == 2);
  }
  SECTION("GLB, a node picked by name") {
    const std::string path = file("robot.glb", glb());
    checkTriangle(geometry::importMesh(path + "#stage", 2.0), 2.0, 5.0);
    CHECK_THROWS_WITH(geometry::importMesh(path + "#arm"), Contains("no node named 'arm'") && Contains("stage") && Contains("leg"));
  }
}

TEST_CASE("importMesh: missing and corrupt files are clear errors", "[mesh][import]") {
  testing::TempDir tmp;
  CHECK_THROWS_WITH(geometry::importMesh(tmp.file("nothing.stl")), Contains("nothing.stl") && Contains("no such mesh file"));
  const std::string bad = tmp.write("bad.glb", "glTF but not really a binary glTF file at all");
  CHECK_THROWS_WITH(geometry::importMesh(bad), Contains("bad.glb") && Contains("cannot read"));
  const std::string garbage = tmp.write("noise.obj", "this is not an OBJ file\n@@@@\n");
  CHECK_THROWS_AS(geometry::importMesh(garbage), geometry::MeshImportError);
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 0.0), Contains("scale must be positive"));
}

TEST_CASE("importMesh: broken PLY files are errors that name the file, never a crash", "[mesh][import][robust]") {
  testing::TempDir tmp;
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  // Each once crashed `render` (a face index past the vertices, or below zero; a truncated binary body).
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("range.ply", header + "3 0 1 99\n"), 1.0), Contains("range.ply") && Contains("out of range"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("negative.ply", header + "3 0 1 -5\n"), 1.0), Contains("negative.ply") && Contains("out of range"));
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 30\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 10\nproperty list uchar int vertex_indices\nend_header\n";
  binary += std::string(60, '\0');  // five of the thirty vertices
  CHECK_THROWS_AS(geometry::importMesh(tmp.write("short.ply", binary), 1.0), geometry::MeshImportError);
  // A header that promises ten million vertices in a few bytes: refused before anything is allocated.
  std::string huge = "ply\nformat binary_little_endian 1.0\nelement vertex 10000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  huge += std::string(16, '\0');
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("huge.ply", huge), 1.0), Contains("huge.ply") && Contains("truncated"));
  // Past the vertex limit, whatever the file holds.
  huge.replace(huge.find("10000000"), 8, "30000000");
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("huger.ply", huge), 1.0), Contains("huger.ply") && Contains("30000000 vertices, over the limit of 20000000"));
}

TEST_CASE("importMesh: a PLY list may claim no more values than its count type and the file hold", "[mesh][import][robust]") {
  testing::TempDir tmp;
  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 8\n1 0 0\n0 1 0\n3 0 1 2\n";
  CHECK(geometry::importMesh(tmp.write("two.ply", ascii + "3 2 1 0\n"), 1.0).triangles.size() == 2);
  // The fuzzer's input: a forty-digit count made assimp reserve 11 GB before reading a value.
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("digits.ply", ascii + std::string(40, '3') + "\n"), 1.0),
                    Contains("digits.ply") && Contains("'vertex_indices' of face 1 claims"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("uchar.ply", ascii + "300 0 1 2\n"), 1.0), Contains("uchar.ply") && Contains("holds at most 255"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("room.ply", ascii + "200 0 1 2\n"), 1.0), Contains("room.ply") && Contains("the rest of its line 3"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("short.ply", ascii + "3 0 1\n"), 1.0), Contains("short.ply") && Contains("the rest of its line 2"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("cut.ply", ascii + "\n \n"), 1.0), Contains("cut.ply") && Contains("face 1 of 2") && Contains("truncated"));
  // assimp reads an element a line: a vertex line one value short once shifted every later
  // value, and a face line of forty digits became a count again (11 GB asked for).
  std::string shifted = ascii + "3 2 1 0\n";
  shifted.replace(shifted.find("0 0 8\n"), 6, "000 8\n");
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("shifted.ply", shifted), 1.0),
                    Contains("shifted.ply") && Contains("line 1 of the PLY body holds too few values for vertex 0 (its 'z' is missing)"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("float.ply", std::string(ascii).replace(ascii.find("list uchar"), 10, "list float")), 1.0),
                    Contains("float.ply") && Contains("COUNT_TYPE an integer type"));

  // Binary, both byte orders: a uint count is read in the file's order and held to the bytes left.
  for (const bool little : {true, false}) {
    std::string binary = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                         " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uint int vertex_indices\nend_header\n";
    const auto u32 = [&](std::uint32_t v) {
      std::string b(4, '\0');
      for (int i = 0; i < 4; ++i) b[static_cast<std::size_t>(little ? i : 3 - i)] = static_cast<char>((v >> (8 * i)) & 0xff);
      return b;
    };
    const auto f32 = [&](float f) {
      std::uint32_t v;
      std::memcpy(&v, &f, 4);
      return u32(v);
    };
    for (const float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) binary += f32(c);
    const std::string name = little ? "little.ply" : "big.ply";
    CHECK(geometry::importMesh(tmp.write(name, binary + u32(3) + u32(0) + u32(1) + u32(2)), 1.0).triangles.size() == 1);
    CHECK_THROWS_WITH(geometry::importMesh(tmp.write("huge-" + name, binary + u32(0xF0000000u) + u32(0) + u32(1) + u32(2)), 1.0),
                      Contains("huge-" + name) && Contains("claims 4026531840 values") && Contains("the rest of the file 3"));
  }
}

TEST_CASE("importMesh: files over the size limit are refused, and the limit can be raised", "[mesh][import][robust]") {
  testing::TempDir tmp;
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  obj += "# " + std::string(3u << 20, 'x') + "\n";  // 3 MiB of comment
  const std::string path = tmp.write("big.obj", obj);
  ::setenv("FACTSTUDIO_MESH_MAX_MB", "1", 1);
  CHECK_THROWS_WITH(geometry::importMesh(path, 1.0), Contains("big.obj") && Contains("over the limit of 1 MiB"));
  ::setenv("FACTSTUDIO_MESH_MAX_MB", "8", 1);
  CHECK(geometry::importMesh(path, 1.0).triangles.size() == 1);
  ::unsetenv("FACTSTUDIO_MESH_MAX_MB");
}

TEST_CASE("importMesh: a small GLB that declares a huge buffer is refused before it is allocated", "[mesh][import][robust]") {
  // Once 70 s and 2 GB of memory before assimp rejected such a file.
  testing::TempDir tmp;
  std::string bytes = glb();
  const std::string honest = R"("byteLength":44})";
  const auto at = bytes.find(honest);
  REQUIRE(at != std::string::npos);
  bytes.replace(at, honest.size(), R"("byteLength":4000000000})");  // same length padded below
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("greedy.glb", bytes), 1.0), Contains("greedy.glb") && Contains("more than its files hold"));
  // A header that claims more bytes than the file has.
  std::string longer = glb();
  longer[8] = '\xff';
  longer[9] = '\xff';
  longer[10] = '\xff';
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("liar.glb", longer), 1.0), Contains("liar.glb") && Contains("GLB header declares"));
  // The honest file still imports.
  CHECK(geometry::importMesh(tmp.write("fine.glb", glb()), 1.0).triangles.size() == 2);
}

TEST_CASE("importMesh: a PLY header must be PLY throughout", "[mesh][import][robust]") {
  testing::TempDir tmp;
  const std::string vertices = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string good = "ply\nformat ascii 1.0\n" + vertices + faces;
  CHECK(geometry::importMesh(tmp.write("good.ply", good), 1.0).triangles.size() == 1);
  // Comments, object information and Windows line ends are PLY too.
  std::string crlf = "ply\r\nformat ascii 1.0\r\ncomment from CAD\r\nobj_info any text\r\n" + vertices + faces;
  CHECK(geometry::importMesh(tmp.write("crlf.ply", crlf), 1.0).triangles.size() == 1);
  // An unknown property type once made assimp spin past 10 s (the fuzzer's input is kept in
  // tests/fuzz/regressions/mesh/); a misspelt coordinate was read as zeros, exit 0.
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    return text.replace(text.find(from), from.size(), to);
  };
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("type.ply", edited("float x", "f<amfloat x")), 1.0), Contains("type.ply") && Contains("line 4") && Contains("TYPE one of"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("misspelt.ply", edited("float y", "float yy")), 1.0), Contains("misspelt.ply") && Contains("no 'y' property"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("keyword.ply", edited("property float z", "py float z")), 1.0), Contains("keyword.ply") && Contains("not a PLY header keyword"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("format.ply", "ply\nformat utf8 1.0\n" + vertices + faces), 1.0), Contains("format.ply") && Contains("the format is"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("magic.ply", "\x02ply\nformat ascii 1.0\n" + vertices + faces), 1.0), Contains("magic.ply") && Contains("starts with the line"));
  // assimp once took files named .gltf that began "Ply", or a blank line and "ply", to its
  // PLY reader, which spun on them; a file is now read only as what its name says.
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("upper.gltf", "Ply\nformat binary_big_endian 1.0\nel\x01\n"), 1.0),
                    Contains("upper.gltf") && Contains("cannot read the mesh"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("blank.gltf", "\n" + good), 1.0), Contains("blank.gltf") && Contains("cannot read the mesh"));
  CHECK(geometry::importMesh(tmp.write("good-again.ply", good), 1.0).triangles.size() == 1);
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("leg", good), 1.0), Contains("leg: cannot read the mesh") && Contains("this name has none"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("leg.mesh2", good), 1.0), Contains("leg.mesh2") && Contains("it has no reader for .mesh2"));
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("count.ply", edited("vertex 3", "vertex 3x")), 1.0), Contains("count.ply") && Contains("element NAME COUNT"));
  // An ASCII body too short for its counts.
  const std::string many = edited("vertex 3", "vertex 3000");
  CHECK_THROWS_WITH(geometry::importMesh(tmp.write("many.ply", many), 1.0), Contains("many.ply") && Contains("truncated"));
}
