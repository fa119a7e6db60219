// The own STL reader (io/stl_surface.h) against VTK's vtkSTLReader, which read STL before it: on
// valid files (VTK's own writer, ASCII and binary, and hand-written files with duplicated corners,
// -0, degenerate facets, several solids, CRLF, upper case, colour lines) both give the same
// vertices in the same order and the same faces, bit for bit; malformed files are errors naming the
// file and line.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "core/input_error.h"
#include "io/stl_surface.h"
#include "io/vtk_polydata.h"
#include "io_fixtures.h"

namespace cm {
namespace {

using namespace std::string_literals;

// vtkSTLReader with its defaults (point merging on), as read_mesh used it.
TriangleMesh read_with_vtk(const std::string& path) {
  vtkNew<vtkSTLReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* pd = r->GetOutput();
  TriangleMesh m;
  m.vertices.resize(pd->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) pd->GetPoint(i, &m.vertices(i, 0));
  m.faces.resize(pd->GetNumberOfPolys(), 3);
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = pd->GetPolys();
  polys->InitTraversal();
  for (long f = 0; polys->GetNextCell(ids); ++f)
    for (int k = 0; k < 3; ++k) m.faces(f, k) = static_cast<int>(ids->GetId(k));
  return m;
}

void expect_same_as_vtk(const std::string& path, long faces) {
  const TriangleMesh ours = io::read_stl_surface(path);
  const TriangleMesh vtk = read_with_vtk(path);
  ASSERT_GT(vtk.faces.rows(), 0) << path;
  EXPECT_EQ(ours.faces.rows(), faces) << path;
  ASSERT_EQ(ours.vertices.rows(), vtk.vertices.rows()) << path;
  ASSERT_EQ(ours.faces.rows(), vtk.faces.rows()) << path;
  for (long i = 0; i < ours.vertices.size(); ++i) {
    EXPECT_EQ(ours.vertices.data()[i], vtk.vertices.data()[i]) << path << " coordinate " << i;
    EXPECT_EQ(std::signbit(ours.vertices.data()[i]), std::signbit(vtk.vertices.data()[i])) << path << " " << i;
  }
  EXPECT_TRUE((ours.faces.array() == vtk.faces.array()).all()) << path;
}

// An icosphere with coordinates that need all of float's digits.
vtkSmartPointer<vtkPolyData> irregular_sphere() {
  TriangleMesh m = test::icosphere(3, 71.3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.37, 0.37);
  for (long i = 0; i < m.vertices.size(); ++i) m.vertices.data()[i] += u(rng);
  return io::polydata_from_mesh(m);
}

std::string binary_stl(const std::string& header, const std::vector<std::array<float, 9>>& triangles) {
  std::string s = header;
  s.resize(80, ' ');
  const auto n = static_cast<uint32_t>(triangles.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : triangles) {
    const float normal[3] = {0, 0, 1};
    s.append(reinterpret_cast<const char*>(normal), 12);
    s.append(reinterpret_cast<const char*>(t.data()), 36);
    s.append(2, '\0');
  }
  return s;
}

void expect_error(const std::string& dir, const std::string& name, const std::string& text,
                  std::initializer_list<const char*> parts) {
  const std::string path = dir + "/" + name;
  test::write_text(path, text);
  try {
    io::read_stl_surface(path);
    ADD_FAILURE() << "expected InputError for " << name;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    for (const char* p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << m << "' lacks '" << p << "'";
  }
}

const char* kFacet =
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\n";

}  // namespace

TEST(StlSurface, VtkWrittenFilesReadAsVtkReadsThem) {
  const std::string dir = test::temp_dir();
  for (const bool binary : {false, true}) {
    const std::string path = dir + (binary ? "/b.stl" : "/a.stl");
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(irregular_sphere());
    if (binary)
      w->SetFileTypeToBinary();
    else
      w->SetFileTypeToASCII();
    w->SetFileName(path.c_str());
    ASSERT_EQ(w->Write(), 1);
    expect_same_as_vtk(path, 1280);
    EXPECT_EQ(io::read_stl_surface(path).vertices.rows(), 642);  // 3 x 1280 corners merged
  }
}

TEST(StlSurface, MergingAsVtk) {
  const std::string dir = test::temp_dir();
  // Shared corners written differently ("1" "1.0" "1e0" "+1"), 0 and -0, a facet whose corners
  // merge (dropped), a corner that differs from another only in the last float digit, two solids,
  // CRLF, upper-case keywords, tabs, blank lines and a colour line.
  const std::string text =
      "solid first one\r\n"
      "color 0.1 0.2 0.3\r\n"
      "  FACET NORMAL 0 0 1\r\n\tOUTER LOOP\r\n"
      "    VERTEX -0 0 0\r\n    VERTEX 1 0 0\r\n    VERTEX 0 1 0\r\n  ENDLOOP\r\n  ENDFACET\r\n"
      "\r\n"
      "facet normal 0 0 1\n outer loop\n"
      "  vertex 1.0 0 0\n  vertex 1e0 1 0\n  vertex 0 1.0 -0.0\n endloop\nendfacet\n"
      "facet normal 0 0 0\n outer loop\n"
      "  vertex 0 0 0\n  vertex 0 0 0\n  vertex 1 1 0\n endloop\nendfacet\n"
      "endsolid first one\n"
      "solid second\n"
      "facet normal 0 0 1\n outer loop\n"
      "  vertex +1 1 0\n  vertex 1.00000012 1 0\n  vertex 2 2 1.5E+01\n endloop\nendfacet\n"
      "endsolid\n\n";
  test::write_text(dir + "/merge.stl", text);
  expect_same_as_vtk(dir + "/merge.stl", 3);
  const TriangleMesh m = io::read_stl_surface(dir + "/merge.stl");
  EXPECT_EQ(m.vertices.rows(), 6);
  EXPECT_TRUE(std::signbit(m.vertices(0, 0)));  // the first spelling of the origin is kept
  EXPECT_EQ(m.vertices(4, 0), double(1.00000012f));
  EXPECT_EQ(m.vertices(5, 2), 15.0);

  // The same triangles as binary STL.
  const std::vector<std::array<float, 9>> tris = {{-0.f, 0, 0, 1, 0, 0, 0, 1, 0},
                                                  {1, 0, 0, 1, 1, 0, 0, 1, -0.f},
                                                  {0, 0, 0, 0, 0, 0, 1, 1, 0},
                                                  {1, 1, 0, 1.00000012f, 1, 0, 2, 2, 15}};
  test::write_text(dir + "/merge-binary.stl", binary_stl("binary", tris));
  expect_same_as_vtk(dir + "/merge-binary.stl", 3);
  const TriangleMesh b = io::read_stl_surface(dir + "/merge-binary.stl");
  EXPECT_EQ((b.vertices - m.vertices).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE((b.faces.array() == m.faces.array()).all());

  // A binary file whose header starts with "solid" (several CAD exporters write that) and even
  // names a facet is binary when its size is what its count declares.
  test::write_text(dir + "/solid-header.stl", binary_stl("solid part facet 1", tris));
  const TriangleMesh s = io::read_stl_surface(dir + "/solid-header.stl");
  EXPECT_EQ((s.vertices - m.vertices).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE((s.faces.array() == m.faces.array()).all());
}

TEST(StlSurface, MalformedAsciiNamesTheLine) {
  const std::string dir = test::temp_dir();
  const std::string f = kFacet;
  expect_error(dir, "nan.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 0 nan 1\n",
               {":5:", "'nan'", "finite"});
  expect_error(dir, "suffix.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 1.5x 0 0\n",
               {":4:", "'1.5x'", "finite"});
  expect_error(dir, "float-range.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 1e39 0 0\n",
               {":4:", "'1e39'", "float32"});
  expect_error(dir, "two-coordinates.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 1 0\n",
               {":4:", "three coordinates"});
  expect_error(dir, "two-vertices.stl",
               "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n endloop\n",
               {":6:", "expected 'vertex x y z'", "three vertices"});
  expect_error(dir, "four-vertices.stl",
               "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"
               "  vertex 1 1 0\n",
               {":7:", "expected 'endloop'"});
  expect_error(dir, "no-loop.stl", "solid t\nfacet normal 0 0 1\n  vertex 0 0 0\n", {":3:", "'outer loop'"});
  expect_error(dir, "bad-normal.stl", "solid t\nfacet normal 0 x 1\n", {":2:", "'facet normal' and three numbers"});
  expect_error(dir, "no-normal.stl", "solid t\nfacet\n", {":2:", "'facet normal' and three numbers"});
  expect_error(dir, "after-endloop.stl",
               "solid t\n" + f.substr(0, f.find(" endloop")) + " endloop junk\nendfacet\nendsolid\n",
               {":7:", "unexpected text after 'endloop'"});
  expect_error(dir, "unknown.stl", "solid t\n" + f + "facets normal 0 0 1\n", {":9:", "expected 'facet normal"});
  expect_error(dir, "no-endsolid.stl", "solid t\n" + f, {"file ends where", "'endsolid'", "truncated"});
  expect_error(dir, "cut.stl", "solid t\n" + f.substr(0, 31), {"file ends where 'vertex x y z'", "truncated"});
  expect_error(dir, "trailing.stl", "solid t\n" + f + "endsolid t\nGARBAGE\n", {":10:", "expected 'solid'"});
  // Binary bytes inside an ASCII file are shown as '?', never copied into the message.
  expect_error(dir, "bytes.stl", "solid t\n" + f + "facet normal 0 0 1\n \x04\x00\x01 loop\n"s,
               {":10:", "expected 'outer loop'", "???"});
}

TEST(StlSurface, BinaryNonFiniteVertexNamesTheTriangle) {
  const std::string dir = test::temp_dir();
  const float nan = std::nanf("");
  test::write_text(dir + "/nan.stl",
                   binary_stl("binary", {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 0, 0, 0, nan, 0}}));
  try {
    io::read_stl_surface(dir + "/nan.stl");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 2 (of 2) has a non-finite vertex coordinate"), std::string::npos)
        << e.what();
  }
}

}  // namespace cm
