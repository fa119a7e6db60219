// Corrupt and hostile mesh files (issue 10, classes 6 and 7) are rejected with the file named,
// never half-read: truncated binary STL, headers declaring more elements than the file holds,
// "nan" coordinates, faces outside the vertices, meshes without area.
#include <gtest/gtest.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#include "core/input_error.h"
#include "io/obj_surface.h"
#include "io/read_mesh.h"
#include "io/vtk_polydata.h"
#include "io_fixtures.h"

namespace {

using cm::InputError;
using cm::TriangleMesh;
using cm::io::read_mesh;

void expect_error(const std::string& path, std::initializer_list<const char*> parts) {
  try {
    read_mesh(path);
    ADD_FAILURE() << "expected InputError for " << path;
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << m << "' lacks '" << p << "'";
  }
}

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(CorruptMeshes, TruncatedBinaryStl) {
  const std::string dir = cm::test::temp_dir();
  vtkNew<vtkSTLWriter> w;
  w->SetInputData(cm::io::polydata_from_mesh(cm::test::icosphere(3, 50.0)));
  w->SetFileTypeToBinary();
  w->SetFileName((dir + "/full.stl").c_str());
  w->Write();
  const std::string bytes = read_bytes(dir + "/full.stl");
  EXPECT_EQ(read_mesh(dir + "/full.stl").faces.rows(), 1280);
  cm::test::write_text(dir + "/half.stl", bytes.substr(0, bytes.size() / 2));
  expect_error(dir + "/half.stl", {"half.stl", "declares 1280 triangles", "truncated"});
  std::string huge = bytes;
  const uint32_t n = 2000000000u;
  std::memcpy(&huge[80], &n, 4);
  cm::test::write_text(dir + "/huge.stl", huge);
  expect_error(dir + "/huge.stl", {"huge.stl", "declares 2000000000 triangles"});
  cm::test::write_text(dir + "/short.stl", "abc");
  expect_error(dir + "/short.stl", {"short.stl", "too short"});
}

TEST(CorruptMeshes, ObjNanCoordinatesAndBadFaces) {
  const std::string dir = cm::test::temp_dir();
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  cm::test::write_text(dir + "/ok.obj", "# comment\n" + tri + "vn 0 0 1\nf 1//1 2//1 3//1\nf -3 -2 -1\n");
  const TriangleMesh m = read_mesh(dir + "/ok.obj");
  EXPECT_EQ(m.vertices.rows(), 3);
  ASSERT_EQ(m.faces.rows(), 2);
  EXPECT_EQ(m.faces(1, 0), 0);
  EXPECT_EQ(m.faces(1, 2), 2);
  cm::test::write_text(dir + "/nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_error(dir + "/nan.obj", {"nan.obj:2", "'nan'", "not a finite number"});
  cm::test::write_text(dir + "/junk.obj", "v 0 0 0\nv 1x 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_error(dir + "/junk.obj", {"junk.obj:2", "'1x'"});
  cm::test::write_text(dir + "/out.obj", tri + "f 1 2 9\n");
  expect_error(dir + "/out.obj", {"out.obj:4", "vertex 9", "3 vertices"});
  cm::test::write_text(dir + "/zero.obj", tri + "f 0 1 2\n");
  expect_error(dir + "/zero.obj", {"zero.obj:4", "not a vertex index"});
  cm::test::write_text(dir + "/two.obj", tri + "f 1 2\n");
  expect_error(dir + "/two.obj", {"two.obj:4", "at least 3 corners"});
}

TEST(CorruptMeshes, ZeroAreaMeshesAreRejected) {
  const std::string dir = cm::test::temp_dir();
  cm::test::write_text(dir + "/line.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 3 3 3\nf 1 2 3\nf 2 3 4\n");
  expect_error(dir + "/line.obj", {"line.obj", "zero area"});
  cm::test::write_text(dir + "/point.obj", "v 5 5 5\nv 5 5 5\nv 5 5 5\nf 1 2 3\n");
  expect_error(dir + "/point.obj", {"point.obj", "zero area"});
  // One degenerate face among good ones is what real meshes contain: accepted.
  cm::test::write_text(dir + "/some.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n");
  EXPECT_EQ(read_mesh(dir + "/some.obj").faces.rows(), 2);
}

TEST(CorruptMeshes, PlyCountsAreCheckedAgainstTheFileSize) {
  const std::string dir = cm::test::temp_dir();
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  cm::test::write_text(dir + "/huge.ply", head + std::string(100, '\0'));
  expect_error(dir + "/huge.ply", {"huge.ply", "declares elements needing at least 24000000001 bytes"});
  cm::test::write_text(dir + "/ascii.ply",
                       "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                       "property float z\nend_header\n0 0 0\n");
  expect_error(dir + "/ascii.ply", {"ascii.ply", "ends early", "truncated, or a corrupt count"});
  cm::test::write_text(dir + "/index.ply",
                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                       "3 0 1 3\n");
  expect_error(dir + "/index.ply", {"index.ply", "face 0 refers to vertex 3"});
  // fuzz_ply: rows without properties have no bytes to check the count against (10^14 rows did not end).
  const std::string vertices =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  cm::test::write_text(dir + "/empty-rows.ply", vertices + "element junk 455555555555555\nend_header\n0 0 0\n");
  expect_error(dir + "/empty-rows.ply",
               {"empty-rows.ply:7", "\"junk\" declares 455555555555555 rows but no properties"});
  cm::test::write_text(dir + "/count-junk.ply", "ply\nformat ascii 1.0\nelement vertex 3ices\nend_header\n");
  expect_error(dir + "/count-junk.ply", {"count-junk.ply:3", "expected \"element <name> <count>\""});
}

TEST(CorruptMeshes, FacesFromIndicesRejectsWrappingValues) {
  const long long ok[3] = {0, 1, 2};
  EXPECT_EQ(cm::faces_from_indices(ok, 1, 3, "faces")(0, 2), 2);
  const long long wraps[3] = {0, 1, (1LL << 32) + 2};
  try {
    cm::faces_from_indices(wraps, 1, 3, "faces");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 0 refers to vertex 4294967298"), std::string::npos) << e.what();
  }
  const long long negative[3] = {0, -1, 2};
  EXPECT_THROW(cm::faces_from_indices(negative, 1, 3, "faces"), InputError);
}

}  // namespace
