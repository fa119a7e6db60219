#include "io/vtk_legacy_surface.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

#include "core/input_error.h"
#include "io/vtk_polydata.h"

namespace cm::io {
namespace {

// Bytes per value of the legacy type names (lower case); 0 for unknown ones.
size_t type_size(const std::string& t) {
  static const std::map<std::string, size_t> sizes = {
      {"unsigned_char", 1}, {"char", 1},          {"unsigned_short", 2}, {"short", 2}, {"unsigned_int", 4},
      {"int", 4},           {"float", 4},         {"unsigned_long", 8},  {"long", 8},  {"double", 8},
      {"vtktypeint64", 8},  {"vtktypeuint64", 8}, {"vtkidtype", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class Reader {
 public:
  Reader(const std::string& path, std::string bytes) : path_(path), b_(std::move(bytes)) {}

  [[noreturn]] void fail(const std::string& what) const { throw_input_error(path_, binary_ ? 0 : line(), what); }
  [[noreturn]] void fail_not_a_number(const std::string& type, const std::string& what, const std::string& w) const {
    fail("expected a number (" + type + ") for " + what + ", found '" + w + "'");
  }

  bool at_end() {
    skip_space();
    return pos_ >= b_.size();
  }

  // The next line, without its end; for the three header lines.
  std::string next_line() {
    const size_t eol = std::min(b_.find('\n', pos_), b_.size());
    std::string l = b_.substr(pos_, eol - pos_);
    pos_ = std::min(eol + 1, b_.size());
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return l;
  }

  // The next word, without moving on.
  std::string peek_word() {
    skip_space();
    size_t end = pos_;
    while (end < b_.size() && !std::isspace(static_cast<unsigned char>(b_[end]))) ++end;
    return b_.substr(pos_, end - pos_);
  }

  std::string word(const std::string& what) {
    skip_space();
    if (pos_ >= b_.size()) fail("legacy VTK file ends early (expected " + what + ")");
    const size_t begin = pos_;
    while (pos_ < b_.size() && !std::isspace(static_cast<unsigned char>(b_[pos_]))) ++pos_;
    return b_.substr(begin, pos_ - begin);
  }

  // A count in a keyword line; `bytes_each` is the least each counted item occupies, so a count
  // the rest of the file cannot hold is an error before anything is allocated.
  size_t count(const std::string& what, size_t bytes_each) {
    const std::string w = word(what);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(w.c_str(), &end, 10);
    if (w.empty() || *end != '\0' || errno == ERANGE || v < 0)
      fail("expected " + what + " (a count >= 0), found '" + w + "'");
    if (double(v) * double(bytes_each) > double(b_.size() - pos_))
      fail(what + " is " + w + " but the file holds only " + std::to_string(b_.size() - pos_) + " more bytes");
    return size_t(v);
  }

  void set_binary(bool binary) { binary_ = binary; }

  // After a keyword line: binary data starts behind its line end.
  void start_data() {
    if (!binary_) return;
    const size_t eol = b_.find('\n', pos_);
    if (eol == std::string::npos) fail("legacy VTK file ends early (expected binary data)");
    pos_ = eol + 1;
  }

  // n values of a legacy type, as doubles (exact for integers up to 2^53).
  std::vector<double> values(size_t n, const std::string& type, const std::string& what) {
    const size_t size = type_size(type);
    if (size == 0) fail("unsupported data type '" + type + "' for " + what);
    std::vector<double> out;
    if (binary_) {
      if (double(n) * double(size) > double(b_.size() - pos_))
        fail("legacy VTK file ends early (expected " + std::to_string(n) + " " + type + " values for " + what + ")");
      out.resize(n);
      for (size_t i = 0; i < n; ++i, pos_ += size) out[i] = binary_value(&b_[pos_], type, size);
      return out;
    }
    if (double(n) * 2 > double(b_.size() - pos_ + 1))
      fail("legacy VTK file ends early (expected " + std::to_string(n) + " values for " + what + ")");
    out.resize(n);
    const bool integer = type != "float" && type != "double";
    const std::string expected = std::to_string(n) + " values for " + what;
    for (size_t i = 0; i < n; ++i) {
      const std::string w = word(expected);
      char* end = nullptr;
      out[i] = integer ? double(std::strtoll(w.c_str(), &end, 10)) : std::strtod(w.c_str(), &end);
      if (*end != '\0') fail_not_a_number(type, what, w);
    }
    return out;
  }

  // METADATA blocks (VTK 9): lines up to an empty one.
  void skip_metadata() {
    next_line();  // the rest of the METADATA line
    while (pos_ < b_.size() && !next_line().empty()) {
    }
  }

 private:
  void skip_space() {
    while (pos_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[pos_]))) ++pos_;
  }
  long line() const { return 1 + long(std::count(b_.begin(), b_.begin() + long(std::min(pos_, b_.size())), '\n')); }

  static double binary_value(const char* p, const std::string& type, size_t size) {
    unsigned char raw[8];
    for (size_t k = 0; k < size; ++k) raw[k] = static_cast<unsigned char>(p[size - 1 - k]);  // big-endian file
    auto as = [&](auto v) {
      std::memcpy(&v, raw, sizeof v);
      return double(v);
    };
    if (type == "float") return as(float());
    if (type == "double") return as(double());
    if (type == "char") return as(int8_t());
    if (type == "unsigned_char") return as(uint8_t());
    if (type == "short") return as(int16_t());
    if (type == "unsigned_short") return as(uint16_t());
    if (type == "int") return as(int32_t());
    if (type == "unsigned_int") return as(uint32_t());
    if (type == "unsigned_long" || type == "vtktypeuint64") return as(uint64_t());
    return as(int64_t());
  }

  std::string path_;
  std::string b_;
  size_t pos_ = 0;
  bool binary_ = false;
};

struct Cells {
  std::vector<int64_t> offsets{0};  // cell c: connectivity[offsets[c] .. offsets[c + 1])
  std::vector<int64_t> connectivity;
};

int64_t as_index(double v, Reader& r, const std::string& what) {
  if (!(v >= 0 && v < 9.2e18) || v != std::floor(v))
    r.fail(what + ": expected an index >= 0, found " + std::to_string(v));
  return int64_t(v);
}

// "KEYWORD n size" was read up to n; reads either layout.
Cells read_cells(Reader& r, const std::string& keyword) {
  const size_t n = r.count(keyword + " cell count", 1);
  const size_t size = r.count(keyword + " size", 1);
  Cells cells;
  r.start_data();
  // 5.x layout: OFFSETS and CONNECTIVITY arrays (n is then the number of offsets).
  // The keyword decides; in a binary file it follows on its own line, as text.
  if (lower(r.peek_word()) == "offsets") {
    r.word("OFFSETS");
    const std::string otype = lower(r.word("OFFSETS type"));
    r.start_data();
    const std::vector<double> off = r.values(n, otype, keyword + " offsets");
    const std::string conn_kw = lower(r.word("CONNECTIVITY"));
    if (conn_kw != "connectivity") r.fail(keyword + ": expected CONNECTIVITY after OFFSETS, found '" + conn_kw + "'");
    const std::string ctype = lower(r.word("CONNECTIVITY type"));
    r.start_data();
    const std::vector<double> conn = r.values(size, ctype, keyword + " connectivity");
    if (off.empty() ? size != 0 : (off.front() != 0 || off.back() != double(size)))
      r.fail(keyword + ": offsets must start at 0 and end at the connectivity size " + std::to_string(size));
    cells.offsets.clear();
    for (size_t i = 0; i < off.size(); ++i) {
      cells.offsets.push_back(as_index(off[i], r, keyword + " offset " + std::to_string(i)));
      if (i > 0 && cells.offsets[i] < cells.offsets[i - 1]) r.fail(keyword + ": offsets must not decrease");
    }
    if (cells.offsets.empty()) cells.offsets.push_back(0);
    for (size_t i = 0; i < conn.size(); ++i) cells.connectivity.push_back(as_index(conn[i], r, keyword + " index"));
    return cells;
  }
  // Classic layout: size integers, "k i j ..." per cell.
  const std::vector<double> v = r.values(size, "int", keyword + " cells");
  size_t at = 0;
  for (size_t c = 0; c < n; ++c) {
    if (at >= v.size())
      r.fail(keyword + ": " + std::to_string(n) + " cells do not fit in size " + std::to_string(size));
    const int64_t k = as_index(v[at++], r, keyword + " cell " + std::to_string(c) + " corner count");
    if (double(k) > double(v.size() - at))
      r.fail(keyword + ": cell " + std::to_string(c) + " has " + std::to_string(k) + " corners, more than size " +
             std::to_string(size) + " holds");
    for (int64_t j = 0; j < k; ++j) cells.connectivity.push_back(as_index(v[at++], r, keyword + " index"));
    cells.offsets.push_back(int64_t(cells.connectivity.size()));
  }
  if (at != v.size())
    r.fail(keyword + ": size " + std::to_string(size) + " does not match its " + std::to_string(n) + " cells (" +
           std::to_string(at) + " values)");
  return cells;
}

void skip_field(Reader& r) {
  r.word("FIELD name");
  const size_t arrays = r.count("FIELD array count", 1);
  for (size_t a = 0; a < arrays; ++a) {
    r.word("FIELD array name");
    const size_t comps = r.count("FIELD array components", 0);
    const size_t tuples = r.count("FIELD array tuples", 0);
    const std::string type = lower(r.word("FIELD array type"));
    if (double(comps) * double(tuples) > 1e12) r.fail("FIELD array too large");
    r.start_data();
    r.values(comps * tuples, type, "FIELD array");
  }
}

void add_cells(vtkCellArray* out, const Cells& cells, size_t n_points, Reader& r, const std::string& keyword) {
  std::vector<vtkIdType> ids;
  for (size_t c = 0; c + 1 < cells.offsets.size(); ++c) {
    const auto b = size_t(cells.offsets[c]), e = size_t(cells.offsets[c + 1]);
    if (e - b < 3)
      r.fail(keyword + " cell " + std::to_string(c) + " has " + std::to_string(e - b) + " corners (expected >= 3)");
    ids.assign(cells.connectivity.begin() + long(b), cells.connectivity.begin() + long(e));
    for (vtkIdType id : ids)
      if (size_t(id) >= n_points)
        r.fail(keyword + " cell " + std::to_string(c) + " uses point " + std::to_string(id) + " but the file has " +
               std::to_string(n_points) + " points");
    out->InsertNextCell(vtkIdType(ids.size()), ids.data());
  }
}

}  // namespace

TriangleMesh read_vtk_legacy_surface(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path, 0, "cannot open legacy VTK file");
  Reader r(path, std::string(std::istreambuf_iterator<char>(f), {}));
  if (r.next_line().rfind("# vtk DataFile", 0) != 0)
    throw_input_error(path, 1, "not a legacy VTK file (expected '# vtk DataFile Version ...' on line 1)");
  r.next_line();  // title
  const std::string format = lower(r.word("ASCII or BINARY"));
  if (format != "ascii" && format != "binary") r.fail("expected ASCII or BINARY on line 3, found '" + format + "'");
  r.set_binary(format == "binary");
  if (lower(r.word("DATASET")) != "dataset" || lower(r.word("dataset type")) != "polydata")
    throw_input_error(path, 0, "legacy VTK file is not POLYDATA (expected a triangle surface)");
  std::vector<double> points;
  std::vector<std::pair<std::string, Cells>> cell_lists;
  while (!r.at_end()) {
    const std::string keyword = lower(r.word("a section keyword"));
    if (keyword == "points") {
      const size_t n = r.count("POINTS count", 3);
      const std::string type = lower(r.word("POINTS type"));
      r.start_data();
      points = r.values(3 * n, type, "POINTS");
    } else if (keyword == "polygons" || keyword == "triangle_strips" || keyword == "vertices" || keyword == "lines") {
      std::string name = keyword;
      for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      Cells cells = read_cells(r, name);
      if (keyword == "polygons" || keyword == "triangle_strips") cell_lists.emplace_back(name, std::move(cells));
    } else if (keyword == "metadata") {
      r.skip_metadata();
    } else if (keyword == "field") {
      skip_field(r);
    } else if (keyword == "point_data" || keyword == "cell_data") {
      break;  // attributes: not part of the surface
    } else {
      r.fail("unexpected keyword '" + keyword + "' (expected POINTS, POLYGONS, TRIANGLE_STRIPS, VERTICES, LINES, " +
             "POINT_DATA or CELL_DATA)");
    }
  }
  const size_t n_points = points.size() / 3;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(vtkIdType(n_points));
  for (size_t i = 0; i < n_points; ++i) pts->SetPoint(vtkIdType(i), &points[3 * i]);
  vtkNew<vtkCellArray> polys, strips;
  for (const auto& [keyword, cells] : cell_lists)
    add_cells(keyword == "POLYGONS" ? polys : strips, cells, n_points, r, keyword);
  vtkNew<vtkPolyData> polydata;
  polydata->SetPoints(pts);
  polydata->SetPolys(polys);
  polydata->SetStrips(strips);
  return mesh_from_polydata(polydata, path);
}

}  // namespace cm::io
