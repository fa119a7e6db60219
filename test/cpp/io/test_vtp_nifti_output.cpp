// write_vtp / read_vtp_arrays round trips, and write_nifti read back with VTK's NIfTI reader.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkPointData.h>

#include <filesystem>
#include <fstream>

#include "core/input_error.h"
#include "io/nifti_file.h"
#include "io/per_vertex_normals.h"
#include "io/read_mesh.h"
#include "io/vtp_file.h"
#include "io_fixtures.h"

namespace cm {

TEST(VtpOutput, MeshAndPointArraysRoundTrip) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = test::icosphere(3, 60.0);
  const size_t n = m.vertices.rows();
  io::PointArrays arrays;
  for (size_t i = 0; i < n; ++i) {
    arrays["APB_kendall"].push_back(std::sin(0.1 * i) / 3.0);
    for (int k = 0; k < 3; ++k) arrays["E"].push_back(1e-3 * i + k + 1.0 / 7);
  }
  io::write_vtp(dir + "/map.vtp", m, arrays);
  const TriangleMesh r = io::read_mesh(dir + "/map.vtp");
  EXPECT_EQ((r.vertices - m.vertices).cwiseAbs().maxCoeff(), 0.0);  // doubles in the file
  EXPECT_TRUE((r.faces.array() == m.faces.array()).all());
  EXPECT_LT((r.normals - io::per_vertex_normals(m.vertices, m.faces)).cwiseAbs().maxCoeff(), 1e-15);
  const io::PointArrays back = io::read_vtp_arrays(dir + "/map.vtp");
  ASSERT_EQ(back.size(), 2u);  // the normals attribute is not returned as a map array
  EXPECT_EQ(back.at("APB_kendall"), arrays["APB_kendall"]);
  EXPECT_EQ(back.at("E"), arrays["E"]);
  // no temporary file left behind
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
}

TEST(VtpOutput, BadArraySizeIsAnInputErrorAndWritesNothing) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = test::icosphere(1);
  try {
    io::write_vtp(dir + "/bad.vtp", m, {{"tau", std::vector<double>(m.vertices.rows() + 1)}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"tau\""), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::ifstream(dir + "/bad.vtp").good());
  EXPECT_THROW(io::write_vtp(dir + "/no_such_folder/x.vtp", m), InputError);
  EXPECT_THROW(io::read_vtp_arrays(dir + "/missing.vtp"), InputError);
}

TEST(NiftiOutput, ValuesAndAffineRoundTrip) {
  const std::string dir = test::temp_dir();
  const std::array<int, 3> dims = {4, 3, 2};
  const std::array<double, 3> origin = {-30.5, 12.0, 40.25}, spacing = {2.0, 2.5, 3.0};
  std::vector<double> values(24);
  for (size_t i = 0; i < values.size(); ++i) values[i] = 0.5 * i - 3;
  for (const std::string name : {"map.nii", "map.nii.gz"}) {
    io::write_nifti(dir + "/" + name, values, origin, spacing, dims);
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName((dir + "/" + name).c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int d[3];
    image->GetDimensions(d);
    EXPECT_EQ(d[0], 4);
    EXPECT_EQ(d[1], 3);
    EXPECT_EQ(d[2], 2);
    double s[3];
    image->GetSpacing(s);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(s[k], spacing[k]);
    vtkDataArray* a = image->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < 24; ++i) EXPECT_EQ(a->GetTuple1(i), values[i]) << i;
    for (vtkMatrix4x4* M : {reader->GetQFormMatrix(), reader->GetSFormMatrix()}) {
      ASSERT_NE(M, nullptr);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(M->GetElement(r, 3), origin[r], 1e-5) << name;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(M->GetElement(r, c), r == c ? 1.0 : 0.0, 1e-6) << name;
      }
    }
  }
  EXPECT_THROW(io::write_nifti(dir + "/x.nii", std::vector<double>(23), origin, spacing, dims), InputError);
}

}  // namespace cm
