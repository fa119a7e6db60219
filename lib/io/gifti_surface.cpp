#include "io/gifti_surface.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/base64_zlib.h"
#include "core/input_error.h"
#include "core/limits.h"
#include "io/vtk_polydata.h"

namespace cm::io {
namespace {

// Plain and gzip-compressed files alike (gzread passes uncompressed data through).
std::string read_maybe_gzipped(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw_input_error(path, 0, "cannot open file (expected a readable GIFTI surface)");
  std::string text;
  char buffer[1 << 16];
  int n;
  while ((n = gzread(f, buffer, sizeof buffer)) > 0) text.append(buffer, n);
  const bool failed = n < 0;
  gzclose(f);
  if (failed) throw_input_error(path, 0, "gzip data is corrupt (expected a .gii or .gii.gz file)");
  return text;
}

std::string attribute(vtkXMLDataElement* e, const char* name) {
  const char* v = e->GetAttribute(name);
  return v ? v : "";
}

struct ArrayLayout {
  long rows = 0, cols = 1;
  size_t type_size = 0;
  std::string type;
  std::string where;  // "DataArray k (INTENT)" for messages
};

std::vector<unsigned char> decode_base64(const std::string& text, const std::string& path, const std::string& where) {
  try {
    const std::string bytes = base64_decode(text);
    return std::vector<unsigned char>(bytes.begin(), bytes.end());
  } catch (const std::invalid_argument& e) {
    throw_input_error(path, 0, where + ": invalid base64 data (" + e.what() + ")");
  }
}

std::vector<unsigned char> inflate_zlib(const std::vector<unsigned char>& in, size_t expected, const std::string& path,
                                        const std::string& where) {
  std::string out;
  try {
    out = zlib_inflate(std::string(in.begin(), in.end()));
  } catch (const std::exception&) {
    out.clear();
  }
  if (out.size() != expected)
    throw_input_error(path, 0, where + ": compressed data is corrupt or does not hold Dim0 x Dim1 values");
  return std::vector<unsigned char>(out.begin(), out.end());
}

std::vector<unsigned char> read_external(vtkXMLDataElement* array, size_t expected, const std::string& path,
                                         const std::string& where) {
  std::string name = attribute(array, "ExternalFileName");
  if (name.empty()) throw_input_error(path, 0, where + ": ExternalFileBinary without ExternalFileName");
  const size_t slash = path.find_last_of('/');
  if (name[0] != '/' && slash != std::string::npos) name = path.substr(0, slash + 1) + name;
  std::ifstream f(name, std::ios::binary | std::ios::ate);
  if (!f) throw_input_error(path, 0, where + ": cannot open external file " + name);
  const long long offset = std::atoll(attribute(array, "ExternalFileOffset").c_str());
  if (offset < 0 || static_cast<long long>(f.tellg()) - offset < static_cast<long long>(expected))
    throw_input_error(path, 0, where + ": external file " + name + " is shorter than Dim0 x Dim1 values");
  f.seekg(offset);
  std::vector<unsigned char> out(expected);
  f.read(reinterpret_cast<char*>(out.data()), expected);
  if (!f) throw_input_error(path, 0, where + ": external file " + name + " is shorter than Dim0 x Dim1 values");
  return out;
}

double binary_value(const unsigned char* p, const ArrayLayout& a, bool swap) {
  unsigned char b[8];
  for (size_t k = 0; k < a.type_size; ++k) b[k] = swap ? p[a.type_size - 1 - k] : p[k];
  if (a.type == "NIFTI_TYPE_FLOAT32") {
    float x;
    std::memcpy(&x, b, 4);
    return x;
  }
  if (a.type == "NIFTI_TYPE_FLOAT64") {
    double x;
    std::memcpy(&x, b, 8);
    return x;
  }
  if (a.type == "NIFTI_TYPE_INT32") {
    int32_t x;
    std::memcpy(&x, b, 4);
    return x;
  }
  return b[0];  // NIFTI_TYPE_UINT8
}

// The array's values in row-major order (rows x cols).
std::vector<double> decode_array(vtkXMLDataElement* array, const ArrayLayout& a, const std::string& path) {
  vtkXMLDataElement* data = array->FindNestedElementWithName("Data");
  const std::string text = data && data->GetCharacterData() ? data->GetCharacterData() : "";
  const std::string encoding = attribute(array, "Encoding");
  // Dim0 x Dim1 bounded before anything is allocated: by the mesh limits, and by what the data can
  // hold (ASCII: >= 1 character per number; base64: 3 bytes per 4 characters; zlib inflates at
  // most ~1032:1; an external file by its size).
  const double declared = double(a.rows) * double(a.cols);
  if (!(declared <= 3.0 * double(limits::kMaxMeshFaces)))
    throw_input_error(path, 0,
                      a.where + ": Dim0 x Dim1 = " + std::to_string((long long)declared) +
                          " values, more than the limit of " + std::to_string(3 * limits::kMaxMeshFaces));
  double can_hold = double(text.size()) + 1;
  if (encoding == "Base64Binary")
    can_hold = (double(text.size()) * 3 / 4 + 3) / double(std::max<size_t>(a.type_size, 1));
  if (encoding == "GZipBase64Binary")
    can_hold = 1100.0 * (double(text.size()) * 3 / 4 + 64) / double(std::max<size_t>(a.type_size, 1));
  if (encoding == "ExternalFileBinary") can_hold = declared;  // read_external checks the file's length
  if (declared > can_hold)
    throw_input_error(path, 0,
                      a.where + ": Dim0 x Dim1 = " + std::to_string((long long)declared) +
                          " values, more than its Data element can hold (corrupt Dim0/Dim1?)");
  const size_t count = static_cast<size_t>(a.rows * a.cols);
  std::vector<double> values;
  values.reserve(count);
  if (encoding == "ASCII") {
    const char* p = text.c_str();
    char* end;
    const bool float32 = a.type == "NIFTI_TYPE_FLOAT32";  // the declared precision, as nibabel reads it
    for (double x = std::strtod(p, &end); end != p; x = std::strtod(p, &end)) {
      values.push_back(float32 ? static_cast<float>(x) : x);
      p = end;
    }
    if (values.size() != count)
      throw_input_error(path, 0,
                        a.where + ": ASCII data holds " + std::to_string(values.size()) +
                            " numbers, expected Dim0 x Dim1 = " + std::to_string(count));
  } else {
    std::vector<unsigned char> bytes;
    const size_t n_bytes = count * a.type_size;
    if (encoding == "Base64Binary")
      bytes = decode_base64(text, path, a.where);
    else if (encoding == "GZipBase64Binary")
      bytes = inflate_zlib(decode_base64(text, path, a.where), n_bytes, path, a.where);
    else if (encoding == "ExternalFileBinary")
      bytes = read_external(array, n_bytes, path, a.where);
    else
      throw_input_error(path, 0,
                        a.where + ": unsupported Encoding \"" + encoding +
                            "\" (expected ASCII, Base64Binary, GZipBase64Binary or ExternalFileBinary)");
    if (bytes.size() != n_bytes)
      throw_input_error(path, 0,
                        a.where + ": binary data holds " + std::to_string(bytes.size()) +
                            " bytes, expected Dim0 x Dim1 x " + std::to_string(a.type_size) + " = " +
                            std::to_string(n_bytes));
    const std::string endian = attribute(array, "Endian");
    uint16_t probe = 1;
    const bool host_little = *reinterpret_cast<unsigned char*>(&probe) == 1;
    const bool swap = (endian == "BigEndian") == host_little;
    for (size_t i = 0; i < count; ++i) values.push_back(binary_value(&bytes[i * a.type_size], a, swap));
  }
  if (attribute(array, "ArrayIndexingOrder") == "ColumnMajorOrder" && a.cols > 1) {
    std::vector<double> row_major(count);
    for (long r = 0; r < a.rows; ++r)
      for (long c = 0; c < a.cols; ++c) row_major[r * a.cols + c] = values[c * a.rows + r];
    values.swap(row_major);
  }
  return values;
}

ArrayLayout layout_of(vtkXMLDataElement* array, int index, const std::string& intent, const std::string& path) {
  ArrayLayout a;
  a.where = "DataArray " + std::to_string(index) + " (" + intent + ")";
  a.type = attribute(array, "DataType");
  if (a.type == "NIFTI_TYPE_FLOAT32" || a.type == "NIFTI_TYPE_INT32")
    a.type_size = 4;
  else if (a.type == "NIFTI_TYPE_FLOAT64")
    a.type_size = 8;
  else if (a.type == "NIFTI_TYPE_UINT8")
    a.type_size = 1;
  else
    throw_input_error(
        path, 0,
        a.where + ": unsupported DataType \"" + a.type + "\" (expected NIFTI_TYPE_FLOAT32, FLOAT64, INT32 or UINT8)");
  const int dims = std::atoi(attribute(array, "Dimensionality").c_str());
  a.rows = std::atol(attribute(array, "Dim0").c_str());
  a.cols = dims >= 2 ? std::atol(attribute(array, "Dim1").c_str()) : 1;
  if (dims != 2 || a.cols != 3 || a.rows < 0)
    throw_input_error(path, 0,
                      a.where + ": expected Dimensionality=\"2\" and Dim1=\"3\", got Dimensionality=\"" +
                          attribute(array, "Dimensionality") + "\" Dim1=\"" + attribute(array, "Dim1") + "\"");
  return a;
}

void apply_pointset_transform(vtkXMLDataElement* array, PointMatrix& v, const std::string& path) {
  vtkXMLDataElement* t = array->FindNestedElementWithName("CoordinateSystemTransformMatrix");
  vtkXMLDataElement* m = t ? t->FindNestedElementWithName("MatrixData") : nullptr;
  if (!m || !m->GetCharacterData()) return;
  Eigen::Matrix4d M;
  const char* p = m->GetCharacterData();
  char* end;
  for (int k = 0; k < 16; ++k, p = end) {
    M(k / 4, k % 4) = std::strtod(p, &end);
    if (end == p) throw_input_error(path, 0, "CoordinateSystemTransformMatrix: expected 16 numbers in MatrixData");
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const Eigen::RowVector3d t_row = M.topRightCorner<3, 1>().transpose();
  v = (v * R.transpose()).rowwise() + t_row;
}

}  // namespace

TriangleMesh read_gifti_surface(const std::string& path, bool apply_transform) {
  const std::string text = read_maybe_gzipped(path);
  vtkSmartPointer<vtkXMLDataElement> root;
  {
    VtkErrors errors(nullptr);
    root.TakeReference(vtkXMLUtilities::ReadElementFromString(text.c_str()));
    errors.throw_if_failed(path, "not a GIFTI file (expected well-formed XML)");
  }
  if (!root || !root->GetName() || std::string(root->GetName()) != "GIFTI")
    throw_input_error(path, 0, "not a GIFTI file (expected well-formed XML with a <GIFTI> root element)");
  TriangleMesh mesh;
  bool have_points = false, have_faces = false;
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* array = root->GetNestedElement(i);
    if (std::string(array->GetName()) != "DataArray") continue;
    const std::string intent = attribute(array, "Intent");
    if (intent == "NIFTI_INTENT_POINTSET" && !have_points) {
      const ArrayLayout a = layout_of(array, i, intent, path);
      const std::vector<double> v = decode_array(array, a, path);
      mesh.vertices = Eigen::Map<const PointMatrix>(v.data(), a.rows, 3);
      if (apply_transform) apply_pointset_transform(array, mesh.vertices, path);
      have_points = true;
    } else if (intent == "NIFTI_INTENT_TRIANGLE" && !have_faces) {
      const ArrayLayout a = layout_of(array, i, intent, path);
      const std::vector<double> v = decode_array(array, a, path);
      mesh.faces.resize(a.rows, 3);
      for (long k = 0; k < a.rows * 3; ++k) mesh.faces.data()[k] = static_cast<int>(v[k]);
      have_faces = true;
    }
  }
  if (!have_points)
    throw_input_error(path, 0, "GIFTI file has no NIFTI_INTENT_POINTSET array (expected a surface, not data)");
  if (!have_faces) throw_input_error(path, 0, "GIFTI file has no NIFTI_INTENT_TRIANGLE array (mesh has no faces)");
  return mesh;
}

}  // namespace cm::io
