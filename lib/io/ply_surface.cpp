#include "io/ply_surface.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

#include "core/input_error.h"
#include "core/limits.h"

namespace cm::io {
namespace {

struct Property {
  std::string name;
  std::string type;        // scalar type, or the list's item type
  std::string count_type;  // list length type; empty for scalars
};

struct Element {
  std::string name;
  long count = 0;
  std::vector<Property> properties;
  int line = 0;  // of its "element" header line
};

size_t type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// Reads scalars one by one from the data part, ASCII tokens or binary values.
class PlyData {
 public:
  PlyData(const std::string& path, std::vector<char> bytes, size_t start, const std::string& format)
      : path_(path), bytes_(std::move(bytes)), pos_(start), format_(format) {
    size_ = bytes_.size();
    bytes_.push_back('\0');  // strtod stops here
    uint16_t probe = 1;
    const bool host_little = *reinterpret_cast<unsigned char*>(&probe) == 1;
    swap_ = (format == "binary_big_endian") == host_little;
  }

  double next(const std::string& type, const std::string& what) {
    if (format_ == "ascii") {
      while (pos_ < size_ && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
      if (pos_ >= size_) truncated(what);
      char* end;
      const double x = std::strtod(&bytes_[pos_], &end);
      if (end == &bytes_[pos_]) throw_input_error(path_, 0, "PLY data: expected a number for " + what);
      pos_ = end - bytes_.data();
      return x;
    }
    const size_t n = type_size(type);
    if (pos_ + n > size_) truncated(what);
    unsigned char b[8];
    for (size_t k = 0; k < n; ++k) b[k] = bytes_[pos_ + (swap_ ? n - 1 - k : k)];
    pos_ += n;
    return decode(b, type);
  }

 private:
  // One scalar of type T from unaligned bytes (memcpy: no aliasing or alignment assumption).
  template <class T>
  static double load(const unsigned char* b) {
    T x;
    std::memcpy(&x, b, sizeof x);
    return static_cast<double>(x);
  }
  static double decode(const unsigned char* b, const std::string& t) {
    if (t == "char" || t == "int8") return static_cast<int8_t>(b[0]);
    if (t == "uchar" || t == "uint8") return b[0];
    if (t == "short" || t == "int16") return load<int16_t>(b);
    if (t == "ushort" || t == "uint16") return load<uint16_t>(b);
    if (t == "int" || t == "int32") return load<int32_t>(b);
    if (t == "uint" || t == "uint32") return load<uint32_t>(b);
    if (t == "float" || t == "float32") return load<float>(b);
    return load<double>(b);
  }
  [[noreturn]] void truncated(const std::string& what) const {
    throw_input_error(path_, 0, "PLY file ends early (truncated?) while reading " + what);
  }

  std::string path_;
  std::vector<char> bytes_;
  size_t pos_, size_ = 0;
  std::string format_;
  bool swap_ = false;
};

int find_property(const Element& e, const std::string& name) {
  for (size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TriangleMesh read_ply_surface(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path, 0, "cannot open PLY file");
  std::vector<char> bytes(std::istreambuf_iterator<char>(f), {});
  // Header: lines up to "end_header".
  std::string format;
  std::vector<Element> elements;
  size_t pos = 0;
  long line_no = 0;
  bool ended = false;
  while (!ended && pos < bytes.size()) {
    size_t eol = pos;
    while (eol < bytes.size() && bytes[eol] != '\n') ++eol;
    std::string line(bytes.begin() + pos, bytes.begin() + eol);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (line_no == 1) {
      if (key != "ply") throw_input_error(path, 1, "not a PLY file (expected \"ply\" on the first line)");
    } else if (key == "format") {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        throw_input_error(path, line_no, "unknown PLY format \"" + format + "\"");
    } else if (key == "element") {
      Element e;
      std::string rest;
      if (!(words >> e.name >> e.count) || e.count < 0 || (words >> rest))
        throw_input_error(path, line_no, "expected \"element <name> <count>\"");
      e.line = line_no;
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw_input_error(path, line_no, "property before any element");
      Property p;
      std::string first;
      words >> first;
      if (first == "list")
        words >> p.count_type >> p.type >> p.name;
      else
        p.type = first, words >> p.name;
      if (p.name.empty() || !type_size(p.type) || (!p.count_type.empty() && !type_size(p.count_type)))
        throw_input_error(path, line_no,
                          "expected \"property <type> <name>\" or \"property list <type> <type> <name>\"");
      elements.back().properties.push_back(p);
    } else if (key == "end_header") {
      ended = true;
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      throw_input_error(path, line_no, "unexpected PLY header line \"" + line + "\"");
    }
  }
  if (!ended || format.empty()) throw_input_error(path, 0, "PLY header without format or end_header");
  // Rows without properties hold no bytes, so the size check below cannot bound their count, and
  // reading 10^14 empty rows would not end (fuzz_ply).
  for (const Element& e : elements)
    if (e.count > 0 && e.properties.empty())
      throw_input_error(path, e.line,
                        "element \"" + e.name + "\" declares " + std::to_string(e.count) + " rows but no properties");

  // Declared element counts against the bytes that are there, before anything is allocated: each
  // element needs at least its scalars (binary) or a digit and a separator per property (ASCII).
  double need = 0;
  for (const Element& e : elements) {
    double per = 0;
    for (const Property& p : e.properties)
      per += format == "ascii" ? 2.0 : double(type_size(p.count_type.empty() ? p.type : p.count_type));
    need += double(e.count) * per;
  }
  const double have = double(bytes.size() - std::min(pos, bytes.size())) + (format == "ascii" ? 1.0 : 0.0);
  if (need > have)
    throw_input_error(path, 0,
                      "PLY file ends early (truncated, or a corrupt count): the header declares elements "
                      "needing at least " +
                          std::to_string((long long)need) + " bytes, the data part has " +
                          std::to_string((long long)have));
  for (const Element& e : elements)
    if (e.name == "vertex" && size_t(e.count) > limits::kMaxMeshVertices)
      throw_input_error(path, 0,
                        "PLY declares " + std::to_string(e.count) + " vertices, more than the limit of " +
                            std::to_string(limits::kMaxMeshVertices));

  PlyData data(path, std::move(bytes), pos, format);
  TriangleMesh mesh;
  std::vector<int> tris;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, il = -1;
    if (is_vertex) {
      ix = find_property(e, "x"), iy = find_property(e, "y"), iz = find_property(e, "z");
      if (ix < 0 || iy < 0 || iz < 0) throw_input_error(path, 0, "PLY vertex element lacks an x, y or z property");
      mesh.vertices.resize(e.count, 3);
    }
    if (is_face) {
      il = find_property(e, "vertex_indices");
      if (il < 0) il = find_property(e, "vertex_index");
      if (il < 0 || e.properties[il].count_type.empty())
        throw_input_error(path, 0, "PLY face element lacks a vertex_indices list property");
    }
    std::vector<double> corners;
    for (long r = 0; r < e.count; ++r) {
      const std::string what = e.name + " " + std::to_string(r) + " of " + std::to_string(e.count);
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        const Property& p = e.properties[k];
        if (p.count_type.empty()) {
          const double x = data.next(p.type, what);
          if (k == ix) mesh.vertices(r, 0) = x;
          if (k == iy) mesh.vertices(r, 1) = x;
          if (k == iz) mesh.vertices(r, 2) = x;
          continue;
        }
        const double n = data.next(p.count_type, what);
        if (n < 0 || n > 1e6) throw_input_error(path, 0, "PLY " + what + ": bad list length");
        corners.resize(static_cast<size_t>(n));
        for (double& c : corners) c = data.next(p.type, what);
        if (k == il) {
          for (double c : corners)
            if (!(c >= 0 && c <= double(std::numeric_limits<int>::max()) && c == std::floor(c)))
              throw_input_error(path, 0,
                                "PLY " + what + ": vertex index " + std::to_string(c) + " is not a valid index");
          for (size_t j = 2; j < corners.size(); ++j)
            tris.insert(tris.end(), {int(corners[0]), int(corners[j - 1]), int(corners[j])});
        }
      }
    }
  }
  mesh.faces = Eigen::Map<const MeshFaces>(tris.data(), static_cast<long>(tris.size() / 3), 3);
  return mesh;
}

}  // namespace cm::io
