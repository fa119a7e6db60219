// .vtp, legacy .vtk, STL, PLY and OBJ files written with VTK's writers (and by hand for
// polygons), read back through read_mesh; and the validation errors every format shares.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>
#include <iterator>

#include "core/input_error.h"
#include "io/read_mesh.h"
#include "io/vtk_polydata.h"
#include "io_fixtures.h"

namespace cm {
namespace {

template <class Writer>
void write_with(const std::string& path, vtkPolyData* pd) {
  vtkNew<Writer> w;
  w->SetFileName(path.c_str());
  w->SetInputData(pd);
  ASSERT_EQ(w->Write(), 1) << path;
}

// The triangles as sets of corner coordinates, for formats that renumber vertices (STL).
std::vector<std::array<double, 9>> sorted_triangles(const TriangleMesh& m) {
  std::vector<std::array<double, 9>> out;
  for (long f = 0; f < m.faces.rows(); ++f) {
    // rotate each triangle so its smallest corner comes first (keeps the winding)
    int first = 0;
    for (int k = 1; k < 3; ++k)
      if (std::lexicographical_compare(&m.vertices(m.faces(f, k), 0), &m.vertices(m.faces(f, k), 0) + 3,
                                       &m.vertices(m.faces(f, first), 0), &m.vertices(m.faces(f, first), 0) + 3))
        first = k;
    std::array<double, 9> t;
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) t[3 * k + d] = m.vertices(m.faces(f, (first + k) % 3), d);
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TriangleMesh sample_mesh() {
  TriangleMesh m = test::icosphere(2, 75.0);
  // values exactly representable in float so every format round-trips without rounding
  for (long i = 0; i < m.vertices.size(); ++i) m.vertices.data()[i] = std::round(m.vertices.data()[i] * 256) / 256;
  return m;
}

}  // namespace

TEST(VtkFormats, EachWriterRoundTrips) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = sample_mesh();
  vtkSmartPointer<vtkPolyData> pd = io::polydata_from_mesh(m);
  write_with<vtkXMLPolyDataWriter>(dir + "/m.vtp", pd);
  write_with<vtkPolyDataWriter>(dir + "/m.vtk", pd);
  write_with<vtkSTLWriter>(dir + "/m.stl", pd);
  write_with<vtkPLYWriter>(dir + "/m.ply", pd);
  write_with<vtkOBJWriter>(dir + "/m.obj", pd);
  for (const std::string ext : {"vtp", "vtk", "ply", "obj"}) {
    const TriangleMesh r = io::read_mesh(dir + "/m." + ext);
    ASSERT_EQ(r.vertices.rows(), m.vertices.rows()) << ext;
    EXPECT_EQ((r.vertices - m.vertices).cwiseAbs().maxCoeff(), 0.0) << ext;
    EXPECT_TRUE((r.faces.array() == m.faces.array()).all()) << ext;
  }
  // STL stores corners per triangle; the reader merges coincident points into shared vertices.
  const TriangleMesh stl = io::read_mesh(dir + "/m.stl");
  EXPECT_EQ(stl.vertices.rows(), m.vertices.rows());
  EXPECT_EQ(sorted_triangles(stl), sorted_triangles(m));
}

TEST(VtkFormats, PolygonsAreTriangulated) {
  const std::string dir = test::temp_dir();
  // A unit square as one quad plus a triangle, in a legacy VTK and an OBJ file written by hand.
  test::write_text(dir + "/q.vtk",
                   "# vtk DataFile Version 3.0\nquad\nASCII\nDATASET POLYDATA\nPOINTS 5 double\n"
                   "0 0 0 1 0 0 1 1 0 0 1 0 0.5 2 0\nPOLYGONS 2 9\n4 0 1 2 3\n3 3 2 4\n");
  test::write_text(dir + "/q.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 2 0\nf 1 2 3 4\nf 4 3 5\n");
  for (const std::string ext : {"vtk", "obj"}) {
    const TriangleMesh r = io::read_mesh(dir + "/q." + ext);
    EXPECT_EQ(r.faces.rows(), 3) << ext;
    EXPECT_EQ(r.vertices.rows(), 5) << ext;
    double area = 0;
    for (long f = 0; f < r.faces.rows(); ++f) {
      const Eigen::Vector3d a = r.vertices.row(r.faces(f, 0)), b = r.vertices.row(r.faces(f, 1)),
                            c = r.vertices.row(r.faces(f, 2));
      area += (b - a).cross(c - a).z() / 2;  // counter-clockwise in the xy plane: positive
    }
    EXPECT_NEAR(area, 1.5, 1e-15) << ext;
    for (long i = 0; i < 5; ++i) EXPECT_NEAR(r.normals(i, 2), 1.0, 1e-15) << ext;
  }
}

TEST(VtkFormats, PlyAsciiBinaryAndBigEndian) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = sample_mesh();
  vtkNew<vtkPLYWriter> w;
  w->SetInputData(io::polydata_from_mesh(m));
  w->SetFileName((dir + "/ascii.ply").c_str());
  w->SetFileTypeToASCII();
  ASSERT_EQ(w->Write(), 1);
  w->SetFileName((dir + "/big.ply").c_str());
  w->SetFileTypeToBinary();
  w->SetDataByteOrderToBigEndian();
  ASSERT_EQ(w->Write(), 1);
  for (const std::string name : {"ascii.ply", "big.ply"}) {
    const TriangleMesh r = io::read_mesh(dir + "/" + name);
    ASSERT_EQ(r.vertices.rows(), m.vertices.rows()) << name;
    EXPECT_EQ((r.vertices - m.vertices).cwiseAbs().maxCoeff(), 0.0) << name;
    EXPECT_TRUE((r.faces.array() == m.faces.array()).all()) << name;
  }
  // By hand: extra vertex properties, a quad (fan-split), an extra element, CRLF line ends.
  test::write_text(dir + "/hand.ply",
                   "ply\r\nformat ascii 1.0\r\ncomment by hand\r\nelement vertex 4\r\nproperty uchar red\r\n"
                   "property double x\r\nproperty double y\r\nproperty double z\r\nelement face 1\r\n"
                   "property list uchar int vertex_indices\r\nelement edge 1\r\nproperty int a\r\nend_header\r\n"
                   "9 0 0 0\r\n9 2 0 0\r\n9 2 3 0\r\n9 0 3 0\r\n4 0 1 2 3\r\n7\r\n");
  const TriangleMesh r = io::read_mesh(dir + "/hand.ply");
  ASSERT_EQ(r.faces.rows(), 2);
  EXPECT_EQ(r.vertices(2, 1), 3.0);
  EXPECT_TRUE((r.faces.row(0).array() == Eigen::Array3i(0, 1, 2).transpose()).all());
  EXPECT_TRUE((r.faces.row(1).array() == Eigen::Array3i(0, 2, 3).transpose()).all());
}

TEST(VtkFormats, TruncatedAndIncompletePlyAreInputErrors) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = sample_mesh();
  vtkNew<vtkPLYWriter> w;
  w->SetInputData(io::polydata_from_mesh(m));
  w->SetFileName((dir + "/full.ply").c_str());
  ASSERT_EQ(w->Write(), 1);
  std::ifstream in(dir + "/full.ply", std::ios::binary);
  const std::string full((std::istreambuf_iterator<char>(in)), {});
  for (double frac : {0.2, 0.5, 0.99}) {
    test::write_text(dir + "/cut.ply", full.substr(0, static_cast<size_t>(frac * full.size())));
    try {
      io::read_mesh(dir + "/cut.ply");
      FAIL() << "expected InputError at " << frac;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ends early"), std::string::npos) << e.what();
    }
  }
  test::write_text(dir + "/noz.ply",
                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n");
  EXPECT_THROW(io::read_mesh(dir + "/noz.ply"), InputError);
}

TEST(VtkFormats, TruncatedLegacyVtkIsAnInputError) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = sample_mesh();
  write_with<vtkPolyDataWriter>(dir + "/full.vtk", io::polydata_from_mesh(m));
  std::ifstream in(dir + "/full.vtk", std::ios::binary);
  const std::string full((std::istreambuf_iterator<char>(in)), {});
  test::write_text(dir + "/cut.vtk", full.substr(0, full.size() * 9 / 10));  // inside CONNECTIVITY
  EXPECT_THROW(io::read_mesh(dir + "/cut.vtk"), InputError);
}

TEST(VtkFormats, PointCloudHasNoFaces) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/p.vtk",
                   "# vtk DataFile Version 3.0\npoints\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n"
                   "0 0 0 1 0 0 0 1 0\nVERTICES 1 4\n3 0 1 2\n");
  try {
    io::read_mesh(dir + "/p.vtk");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no faces"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("p.vtk"), std::string::npos) << e.what();
  }
}

TEST(VtkFormats, NanCoordinateNamesTheVertex) {
  const std::string dir = test::temp_dir();
  TriangleMesh m = test::icosphere(1);
  m.vertices(2, 0) = std::nan("");
  write_with<vtkXMLPolyDataWriter>(dir + "/nan.vtp", io::polydata_from_mesh(m));
  try {
    io::read_mesh(dir + "/nan.vtp");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2"), std::string::npos) << e.what();
  }
}

// fuzz_vtp's finding: cells referring to points the file does not have crashed vtkTriangleFilter.
TEST(VtkFormats, FacesBeyondThePointsAreInputErrors) {
  const std::string dir = test::temp_dir();
  const std::string polys =
      "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 2 1 0 1 3</DataArray>"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3 6</DataArray></Polys>";
  const auto vtp = [&](int n_points, const std::string& coords) {
    return "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\" version=\"0.1\"><PolyData>"
           "<Piece NumberOfPoints=\"" +
           std::to_string(n_points) +
           "\" NumberOfPolys=\"2\">"
           "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">" +
           coords + "</DataArray></Points>" + polys + "</Piece></PolyData></VTKFile>";
  };
  test::write_text(dir + "/none.vtp", vtp(0, ""));
  test::write_text(dir + "/three.vtp", vtp(3, "0 0 0 1 0 0 0 1 0"));
  test::write_text(dir + "/four.vtp", vtp(4, "0 0 0 1 0 0 0 1 0 0 0 1"));
  EXPECT_EQ(io::read_mesh(dir + "/four.vtp").faces.rows(), 2);  // the same file, consistent
  for (const auto& [file, expected] : {std::pair{"none.vtp", "point ids 0 to 3 but the file has no points"},
                                       std::pair{"three.vtp", "point ids 0 to 3, expected 0 to 2"}}) {
    try {
      io::read_mesh(dir + "/" + file);
      ADD_FAILURE() << "expected InputError for " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  test::write_text(dir + "/three.vtk",
                   "# vtk DataFile Version 3.0\nq\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n"
                   "0 0 0 1 0 0 0 1 0\nPOLYGONS 2 8\n3 0 2 1\n3 0 1 3\n");
  EXPECT_THROW(io::read_mesh(dir + "/three.vtk"), InputError);
}

TEST(VtkFormats, UnreadableMissingAndUnknownFilesAreInputErrors) {
  const std::string dir = test::temp_dir();
  EXPECT_THROW(io::read_mesh(dir + "/does_not_exist.vtp"), InputError);
  EXPECT_THROW(io::read_mesh(dir), InputError);
  test::write_text(dir + "/garbage.vtp", "<VTKFile type=\"PolyData\"> not really");
  EXPECT_THROW(io::read_mesh(dir + "/garbage.vtp"), InputError);
  test::write_text(dir + "/garbage.ply", "not a ply file\n");
  EXPECT_THROW(io::read_mesh(dir + "/garbage.ply"), InputError);
  test::write_text(dir + "/mesh.xyz", "1 2 3\n");
  try {
    io::read_mesh(dir + "/mesh.xyz");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown mesh format"), std::string::npos) << e.what();
  }
}

}  // namespace cm
