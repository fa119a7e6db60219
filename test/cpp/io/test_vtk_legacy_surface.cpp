// Legacy VTK reader (io/vtk_legacy_surface.h) against VTK's own writer and triangle filter: ASCII
// and BINARY files in the 5.1 layout, the classic cell layout written by hand, triangle strips,
// and the malformed inputs that crashed vtkPolyDataReader (fuzzing, docs/reliability.md).
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>

#include <fstream>
#include <iterator>

#include "core/input_error.h"
#include "io/read_mesh.h"
#include "io/vtk_legacy_surface.h"
#include "io/vtk_polydata.h"
#include "io_fixtures.h"

namespace cm {
namespace {

void expect_error(const std::string& path, const std::string& part) {
  try {
    io::read_vtk_legacy_surface(path);
    FAIL() << "expected InputError for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// An icosphere with a point array (VTK then writes METADATA blocks) and a triangle strip.
vtkSmartPointer<vtkPolyData> sample() {
  vtkSmartPointer<vtkPolyData> pd = io::polydata_from_mesh(test::icosphere(1, 50.0));
  vtkPoints* p = pd->GetPoints();
  const vtkIdType base = p->GetNumberOfPoints();
  for (int i = 0; i < 5; ++i) p->InsertNextPoint(100 + i, (i % 2) * 3.5, -1.25 * i);
  vtkNew<vtkCellArray> strips;
  const vtkIdType ids[5] = {base, base + 1, base + 2, base + 3, base + 4};
  strips->InsertNextCell(5, ids);
  pd->SetStrips(strips);
  double range[2];
  p->GetData()->GetRange(range, -1);  // gives the array information keys, written as METADATA
  return pd;
}

TEST(VtkLegacySurface, MatchesVtkWriterAndTriangleFilterAsciiAndBinary) {
  const std::string dir = test::temp_dir();
  vtkSmartPointer<vtkPolyData> pd = sample();
  const TriangleMesh expected = io::mesh_from_polydata(pd, "reference");
  ASSERT_EQ(expected.faces.rows(), 80 + 3);
  for (bool binary : {false, true}) {
    const std::string path = dir + (binary ? "/b.vtk" : "/a.vtk");
    vtkNew<vtkPolyDataWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(pd);
    if (binary) w->SetFileTypeToBinary();
    ASSERT_EQ(w->Write(), 1);
    const TriangleMesh m = io::read_vtk_legacy_surface(path);
    ASSERT_EQ(m.vertices.rows(), expected.vertices.rows()) << path;
    // ASCII holds the float32 points VTK writes with 9 digits; binary holds them exactly.
    EXPECT_LE((m.vertices - expected.vertices).cwiseAbs().maxCoeff(), binary ? 0.0 : 1e-5) << path;
    EXPECT_TRUE((m.faces.array() == expected.faces.array()).all()) << path;
  }
}

TEST(VtkLegacySurface, ClassicCellLayoutStripsAndIgnoredSections) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/c.vtk",
                   "# vtk DataFile Version 2.0\nclassic\nASCII\nDATASET POLYDATA\n"
                   "FIELD FieldData 1\nTIME 1 1 double\n2.5\n"
                   "POINTS 5 float\n0 0 0 1 0 0 1 1 0 0 1 0 2 2 0\nVERTICES 1 2\n1 4\nLINES 1 3\n2 0 4\n"
                   "TRIANGLE_STRIPS 1 5\n4 0 1 3 2\nPOLYGONS 1 4\n3 1 4 2\n"
                   "POINT_DATA 5\nSCALARS s float 1\nLOOKUP_TABLE default\n1 2 3 4 5\n");
  const TriangleMesh m = io::read_vtk_legacy_surface(dir + "/c.vtk");
  ASSERT_EQ(m.vertices.rows(), 5);
  ASSERT_EQ(m.faces.rows(), 3);
  // vtkTriangleFilter: polygons first, then strips with alternating winding.
  EXPECT_TRUE((m.faces.row(0).array() == Eigen::Array3i(1, 4, 2).transpose()).all()) << m.faces;
  EXPECT_TRUE((m.faces.row(1).array() == Eigen::Array3i(0, 1, 3).transpose()).all()) << m.faces;
  EXPECT_TRUE((m.faces.row(2).array() == Eigen::Array3i(3, 1, 2).transpose()).all()) << m.faces;
}

TEST(VtkLegacySurface, MalformedFilesAreInputErrors) {
  const std::string dir = test::temp_dir();
  const std::string head =
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
      "0 0 0 10 0 0 0 10 0 0 0 10\n";
  auto file = [&](const std::string& name, const std::string& text) {
    test::write_text(dir + "/" + name, text);
    return dir + "/" + name;
  };
  // These three crashed vtkPolyDataReader (null pointer read in vtkDataReader::ReadString).
  expect_error(file("short.vtk", head + "POLYGONS 2 8\n3 0 1 2\n3 1 2\nPOINT_DATA 4\n"), "POLYGONS");
  expect_error(file("byte.vtk", head + "POLYGONS 1 4\n3 1\xb4"
                                       "2 3\n"),
               "expected a number");
  expect_error(file("cut.vtk", head + "POLYGONS 2 8\n3 0 1 2\n3 1"), "ends early");
  expect_error(file("index.vtk", head + "POLYGONS 1 4\n3 0 1 4\n"), "uses point 4");
  expect_error(file("corners.vtk", head + "POLYGONS 1 3\n2 0 1\n"), "2 corners");
  expect_error(file("huge.vtk", head + "POLYGONS 2000000000 2000000000\n3 0 1 2\n"), "holds only");
  expect_error(file("points.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 9e9 float\n"),
               "POINTS");
  expect_error(file("grid.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_GRID\n"), "not POLYDATA");
  expect_error(file("nohead.vtk", "solid x\n"), "not a legacy VTK file");
  expect_error(
      file("offsets.vtk", head + "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2\n"),
      "offsets");
  expect_error(file("type.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 1 quad\n0 0 0\n"),
               "unsupported data type");
  // Through read_mesh the reader serves .vtk files.
  EXPECT_THROW(io::read_mesh(dir + "/short.vtk"), InputError);
}

}  // namespace
}  // namespace cm
