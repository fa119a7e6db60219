// lib/core against independent references: RFC 4648 test vectors and Python's base64/zlib/gzip
// output for the codec; Eigen's general inverse and exact rotations for the rigid transforms;
// InputError messages naming file, line and what was expected (CSV and output files: their own
// test files).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/base64_zlib.h"
#include "core/ends_with.h"
#include "core/input_error.h"
#include "core/rigid_transform.h"
#include "core/triangle_mesh.h"
#include "support/input_error.h"
#include "support/meshes.h"
#include "support/temp_files.h"

namespace cm {
namespace {

TEST(Base64, Rfc4648TestVectors) {
  const std::pair<const char*, const char*> v[] = {{"", ""},
                                                   {"f", "Zg=="},
                                                   {"fo", "Zm8="},
                                                   {"foo", "Zm9v"},
                                                   {"foob", "Zm9vYg=="},
                                                   {"fooba", "Zm9vYmE="},
                                                   {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : v) {
    EXPECT_EQ(base64_encode(plain), coded);
    EXPECT_EQ(base64_decode(coded), plain);
  }
}

TEST(Base64, UrlSafeAlphabetWhiteSpaceAndBadCharacters) {
  const std::string bytes = {char(251), char(255), char(191)};
  EXPECT_EQ(base64_encode(bytes), "+/+/");  // Python: base64.b64encode(bytes([251, 255, 191]))
  EXPECT_EQ(base64_decode("-_-_"), bytes);  // base64.urlsafe_b64encode
  EXPECT_EQ(base64_decode(" Zm9v\n YmFy\r\n"), "foobar");
  try {
    base64_decode("Zm9v*mFy");
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'*' at offset 4"), std::string::npos) << e.what();
  }
}

TEST(Zlib, DecodesPythonZlibAndGzipStreams) {
  EXPECT_EQ(zlib_inflate(base64_decode("eJzLSM3JyQcABiwCFQ==")), "hello");  // zlib.compress(b'hello')
  EXPECT_EQ(zlib_inflate(base64_decode("H4sIAAAAAAACA8tIzcnJVyjPL8pJAQCFEUoNCwAAAA==")),
            "hello world");  // gzip.compress(b'hello world', mtime=0)
  std::string big;
  for (int i = 0; i < 200000; ++i) big += char('a' + (i * 7919) % 26);
  EXPECT_EQ(zlib_inflate(zlib_deflate(big)), big);
  std::string corrupt = zlib_deflate(big);
  corrupt.resize(corrupt.size() / 2);
  EXPECT_THROW(zlib_inflate(corrupt), std::invalid_argument);
  EXPECT_THROW(zlib_inflate("not zlib at all"), std::invalid_argument);
}

TEST(EndsWith, Suffixes) {
  EXPECT_TRUE(ends_with("head.nii.gz", ".nii.gz"));
  EXPECT_TRUE(ends_with("x", ""));
  EXPECT_FALSE(ends_with("gz", ".gz"));
  EXPECT_FALSE(ends_with("head.NII", ".nii"));
}

TEST(RigidTransform, InverseAndNearestRotationAgainstEigen) {
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() << 12.5, -40, 7;
  EXPECT_LT((rigid_inverse(T) - T.inverse()).cwiseAbs().maxCoeff(), 1e-13);
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  Eigen::Matrix3d noisy = R;
  noisy(0, 1) += 1e-3;
  EXPECT_LT((nearest_rotation(R) - R).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((nearest_rotation(noisy) - R).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(std::abs(nearest_rotation(noisy).determinant() - 1), 1e-12);
  EXPECT_LT(orthonormality_error(R), 1e-14);
}

TEST(RigidTransform, PoseFilesRoundTripAndBadRowsNameTheLine) {
  const std::string ok = test::write_temp("pose.txt", "# a comment\n1 0 0 10\n0,1,0,20\n0 0 1 30\n0 0 0 1\n");
  const Pose T = read_pose_file(ok);
  EXPECT_EQ(T(0, 3), 10);
  EXPECT_EQ(T(1, 3), 20);
  EXPECT_EQ(T(2, 3), 30);
  const std::string bad = test::write_temp("bad.txt", "1 0 0 0\n0 1 0 0\n0 0 1\n0 0 0 1\n");
  test::expect_input_error([&] { read_pose_file(bad); }, {"bad.txt", ":3"});
  const std::string skew = test::write_temp("skew.txt", "1 0.5 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  test::expect_input_error([&] { read_pose_file(skew); }, {"skew.txt"});
}

TEST(TriangleMesh, ValidateNamesTheProblem) {
  TriangleMesh m = test::icosphere(1);
  EXPECT_NO_THROW(validate_mesh(m, "ico.vtp"));
  TriangleMesh bad_face = m;
  bad_face.faces(3, 1) = int(m.vertices.rows());
  test::expect_input_error([&] { validate_mesh(bad_face, "ico.vtp"); }, {"ico.vtp", "face 3"});
  TriangleMesh nan_vertex = m;
  nan_vertex.vertices(5, 2) = std::nan("");
  test::expect_input_error([&] { validate_mesh(nan_vertex, "ico.vtp"); }, {"vertex 5", "non-finite"});
  TriangleMesh cloud = m;
  cloud.faces.resize(0, 3);
  test::expect_input_error([&] { validate_mesh(cloud, "ico.vtp"); }, {"no faces"});
}

TEST(Icosphere, VerticesOnTheSphereAndEulerCharacteristic) {
  for (int levels : {0, 1, 3}) {
    const TriangleMesh m = test::icosphere(levels, 70);
    const long V = m.vertices.rows(), F = m.faces.rows();
    EXPECT_EQ(F, 20 * (1L << (2 * levels)));
    EXPECT_EQ(V - 3 * F / 2 + F, 2);  // V - E + F for a closed genus-0 surface
    EXPECT_LT((m.vertices.rowwise().norm().array() - 70).abs().maxCoeff(), 1e-12);
  }
}

}  // namespace
}  // namespace cm
