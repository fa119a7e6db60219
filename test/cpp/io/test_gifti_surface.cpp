// GIFTI files written here in each encoding (ASCII, Base64Binary, GZipBase64Binary), byte order
// and indexing order, read back through read_mesh and compared with the mesh they were made of.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <sstream>

#include "core/input_error.h"
#include "io/read_mesh.h"
#include "io_fixtures.h"

namespace cm {
namespace {

struct GiftiStyle {
  std::string encoding = "ASCII";
  bool big_endian = false;
  bool column_major = false;
  bool gzip_file = false;
};

template <class T>
std::string raw_bytes(const std::vector<T>& values, bool big_endian) {
  std::string out(values.size() * sizeof(T), '\0');
  std::memcpy(&out[0], values.data(), out.size());
  if (big_endian)  // the test machine is little-endian (x86-64)
    for (size_t i = 0; i < values.size(); ++i)
      std::reverse(out.begin() + i * sizeof(T), out.begin() + (i + 1) * sizeof(T));
  return out;
}

std::string zlib_compress(const std::string& in) {
  uLongf n = compressBound(in.size());
  std::string out(n, '\0');
  compress(reinterpret_cast<Bytef*>(&out[0]), &n, reinterpret_cast<const Bytef*>(in.data()), in.size());
  out.resize(n);
  return out;
}

template <class T>
std::string data_array(const std::string& intent, const std::string& type, std::vector<T> values, long rows,
                       const GiftiStyle& s) {
  if (s.column_major) {
    std::vector<T> col(values.size());
    for (long r = 0; r < rows; ++r)
      for (int c = 0; c < 3; ++c) col[c * rows + r] = values[r * 3 + c];
    values = col;
  }
  std::ostringstream data;
  data.precision(17);
  if (s.encoding == "ASCII") {
    for (size_t i = 0; i < values.size(); ++i) data << values[i] << (i % 3 == 2 ? "\n" : " ");
  } else {
    std::string bytes = raw_bytes(values, s.big_endian);
    if (s.encoding == "GZipBase64Binary") bytes = zlib_compress(bytes);
    const std::string b64 = test::base64_encode(bytes);
    for (size_t i = 0; i < b64.size(); i += 76) data << b64.substr(i, 76) << "\n";  // wrapped lines
  }
  std::ostringstream x;
  x << "  <DataArray Intent=\"" << intent << "\" DataType=\"" << type << "\" ArrayIndexingOrder=\""
    << (s.column_major ? "ColumnMajorOrder" : "RowMajorOrder") << "\" Dimensionality=\"2\" Dim0=\"" << rows
    << "\" Dim1=\"3\" Encoding=\"" << s.encoding << "\" Endian=\"" << (s.big_endian ? "BigEndian" : "LittleEndian")
    << "\" ExternalFileName=\"\" ExternalFileOffset=\"\">\n";
  if (intent == "NIFTI_INTENT_POINTSET")
    x << "   <CoordinateSystemTransformMatrix><DataSpace><![CDATA[NIFTI_XFORM_UNKNOWN]]></DataSpace>"
         "<TransformedSpace><![CDATA[NIFTI_XFORM_TALAIRACH]]></TransformedSpace>"
         "<MatrixData>0 -1 0 10\n1 0 0 20\n0 0 1 30\n0 0 0 1</MatrixData></CoordinateSystemTransformMatrix>\n";
  x << "   <Data>" << data.str() << "</Data>\n  </DataArray>\n";
  return x.str();
}

std::string gifti_text(const TriangleMesh& m, const GiftiStyle& s, bool with_faces = true) {
  std::vector<float> v(m.vertices.data(), m.vertices.data() + m.vertices.size());
  std::vector<int32_t> f(m.faces.data(), m.faces.data() + m.faces.size());
  std::string x =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!DOCTYPE GIFTI SYSTEM \"http://gifti.projects.nitrc.org/gifti.dtd\">\n"
      "<GIFTI Version=\"1.0\" NumberOfDataArrays=\"2\">\n <MetaData><MD><Name><![CDATA[Date]]></Name>"
      "<Value><![CDATA[today]]></Value></MD></MetaData>\n <LabelTable/>\n";
  x += data_array("NIFTI_INTENT_POINTSET", "NIFTI_TYPE_FLOAT32", v, m.vertices.rows(), s);
  if (with_faces) x += data_array("NIFTI_INTENT_TRIANGLE", "NIFTI_TYPE_INT32", f, m.faces.rows(), s);
  return x + "</GIFTI>\n";
}

void write_gifti(const std::string& path, const std::string& text, bool gzip_file) {
  if (!gzip_file) return test::write_text(path, text);
  gzFile g = gzopen(path.c_str(), "wb");
  gzwrite(g, text.data(), static_cast<unsigned>(text.size()));
  gzclose(g);
}

TriangleMesh sample_mesh() {
  TriangleMesh m = test::icosphere(2, 65.0);
  m.vertices.col(2).array() += 20.5;
  return m;
}

void expect_same(const TriangleMesh& r, const TriangleMesh& m, const std::string& what) {
  ASSERT_EQ(r.vertices.rows(), m.vertices.rows()) << what;
  ASSERT_EQ(r.faces.rows(), m.faces.rows()) << what;
  EXPECT_LT((r.vertices - m.vertices).cwiseAbs().maxCoeff(), 1e-5) << what;  // float32 in the file
  EXPECT_TRUE((r.faces.array() == m.faces.array()).all()) << what;
}

}  // namespace

TEST(GiftiSurface, EveryEncodingByteOrderAndIndexingOrder) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = sample_mesh();
  int k = 0;
  for (const std::string enc : {"ASCII", "Base64Binary", "GZipBase64Binary"})
    for (bool big : {false, true})
      for (bool col : {false, true})
        for (bool gz : {false, true}) {
          GiftiStyle s{enc, big, col, gz};
          const std::string path = dir + "/m" + std::to_string(k++) + (gz ? ".gii.gz" : ".gii");
          write_gifti(path, gifti_text(m, s), gz);
          expect_same(io::read_mesh(path), m, path + " " + enc + (big ? " big" : "") + (col ? " col" : ""));
        }
}

TEST(GiftiSurface, TransformIgnoredByDefaultAppliedOnRequest) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = sample_mesh();
  write_gifti(dir + "/t.gii", gifti_text(m, {"Base64Binary"}), false);
  expect_same(io::read_mesh(dir + "/t.gii"), m, "default");
  io::MeshReadOptions o;
  o.apply_gifti_transform = true;
  const TriangleMesh r = io::read_mesh(dir + "/t.gii", o);
  for (long i = 0; i < m.vertices.rows(); i += 17) {  // x' = -y + 10, y' = x + 20, z' = z + 30
    EXPECT_NEAR(r.vertices(i, 0), -m.vertices(i, 1) + 10, 1e-4);
    EXPECT_NEAR(r.vertices(i, 1), m.vertices(i, 0) + 20, 1e-4);
    EXPECT_NEAR(r.vertices(i, 2), m.vertices(i, 2) + 30, 1e-4);
  }
}

TEST(GiftiSurface, MissingTriangleArrayMeansNoFaces) {
  const std::string dir = test::temp_dir();
  write_gifti(dir + "/p.gii", gifti_text(sample_mesh(), {}, false), false);
  try {
    io::read_mesh(dir + "/p.gii");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no faces"), std::string::npos) << e.what();
  }
}

TEST(GiftiSurface, WrongValueCountAndBadXmlAreInputErrors) {
  const std::string dir = test::temp_dir();
  std::string text = gifti_text(sample_mesh(), {});
  const size_t at = text.find("Dim0=\"162\"");  // level-2 icosphere: 162 vertices
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "Dim0=\"163\"");
  write_gifti(dir + "/n.gii", text, false);
  try {
    io::read_mesh(dir + "/n.gii");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected Dim0 x Dim1 = 489"), std::string::npos) << e.what();
  }
  test::write_text(dir + "/bad.gii", "<GIFTI><DataArray></GIFTI");
  EXPECT_THROW(io::read_mesh(dir + "/bad.gii"), InputError);
  test::write_text(dir + "/nan.gii", [] {
    TriangleMesh m = sample_mesh();
    m.vertices(5, 1) = std::nan("");
    return gifti_text(m, {"Base64Binary"});
  }());
  try {
    io::read_mesh(dir + "/nan.gii");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos) << e.what();
  }
}

}  // namespace cm

namespace cm {

TEST(GiftiSurface, ExternalFileBinaryRelativeToTheGiftiFile) {
  const std::string dir = test::temp_dir();
  const TriangleMesh m = sample_mesh();
  std::vector<float> v(m.vertices.data(), m.vertices.data() + m.vertices.size());
  std::vector<int32_t> f(m.faces.data(), m.faces.data() + m.faces.size());
  const std::string header(16, 'x'), vbytes = raw_bytes(v, false), fbytes = raw_bytes(f, true);
  test::write_text(dir + "/ext.dat", header + vbytes + fbytes);
  auto array = [&](const char* intent, const char* type, long rows, size_t offset, const char* endian) {
    return std::string("<DataArray Intent=\"") + intent + "\" DataType=\"" + type +
           "\" ArrayIndexingOrder=\"RowMajorOrder\" Dimensionality=\"2\" Dim0=\"" + std::to_string(rows) +
           "\" Dim1=\"3\" Encoding=\"ExternalFileBinary\" Endian=\"" + endian +
           "\" ExternalFileName=\"ext.dat\" ExternalFileOffset=\"" + std::to_string(offset) +
           "\"><Data/></DataArray>\n";
  };
  test::write_text(
      dir + "/ext.gii",
      "<?xml version=\"1.0\"?>\n<GIFTI Version=\"1.0\" NumberOfDataArrays=\"2\">\n" +
          array("NIFTI_INTENT_POINTSET", "NIFTI_TYPE_FLOAT32", m.vertices.rows(), 16, "LittleEndian") +
          array("NIFTI_INTENT_TRIANGLE", "NIFTI_TYPE_INT32", m.faces.rows(), 16 + vbytes.size(), "BigEndian") +
          "</GIFTI>\n");
  expect_same(io::read_mesh(dir + "/ext.gii"), m, "external");
}

}  // namespace cm
