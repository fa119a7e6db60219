#include "io/obj_surface.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/input_error.h"
#include "core/limits.h"

namespace cm::io {
namespace {

double coordinate(const std::string& token, const std::string& path, long line) {
  const char* s = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !std::isfinite(v) || errno == ERANGE)
    throw_input_error(path, line, "vertex coordinate '" + token + "' is not a finite number");
  return v;
}

// 0-based vertex index of one face corner ("i", "i/t", "i//n", "i/t/n"; negative = relative).
long long corner(const std::string& token, long long defined, const std::string& path, long line) {
  const std::string head = token.substr(0, token.find('/'));
  const char* s = head.c_str();
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || i == 0)
    throw_input_error(path, line, "face corner '" + token + "' is not a vertex index (1-based, or negative relative)");
  return i > 0 ? i - 1 : defined + i;
}

}  // namespace

TriangleMesh read_obj_surface(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw_input_error(path, 0, "cannot open OBJ file");
  std::vector<double> xyz;
  std::vector<long long> corners;
  std::vector<long> corner_lines;
  std::string text;
  long line = 0;
  while (std::getline(f, text)) {
    ++line;
    std::istringstream in(text);
    std::string key;
    if (!(in >> key) || key[0] == '#') continue;
    if (key == "v") {
      std::vector<std::string> tokens;
      for (std::string t; in >> t;) tokens.push_back(t);
      if (tokens.size() != 3 && tokens.size() != 4)
        throw_input_error(
            path, line,
            "expected 'v x y z' (3 coordinates, optionally w), found " + std::to_string(tokens.size()) + " values");
      for (int k = 0; k < 3; ++k) xyz.push_back(coordinate(tokens[k], path, line));
      if (xyz.size() / 3 > limits::kMaxMeshVertices)
        throw_input_error(path, line, "more than " + std::to_string(limits::kMaxMeshVertices) + " vertices");
    } else if (key == "f") {
      std::vector<long long> poly;
      const long long defined = static_cast<long long>(xyz.size() / 3);
      for (std::string t; in >> t;) poly.push_back(corner(t, defined, path, line));
      if (poly.size() < 3)
        throw_input_error(path, line, "a face needs at least 3 corners, found " + std::to_string(poly.size()));
      for (size_t j = 2; j < poly.size(); ++j) {
        corners.insert(corners.end(), {poly[0], poly[j - 1], poly[j]});
        corner_lines.push_back(line);
      }
      if (corner_lines.size() > limits::kMaxMeshFaces)
        throw_input_error(path, line, "more than " + std::to_string(limits::kMaxMeshFaces) + " faces");
    }
    // vt, vn, vp, g, o, s, l, p, usemtl, mtllib and unknown statements carry no surface: ignored.
  }
  if (f.bad()) throw_input_error(path, line, "read error");
  TriangleMesh mesh;
  const long long n = static_cast<long long>(xyz.size() / 3);
  mesh.vertices = Eigen::Map<const PointMatrix>(xyz.data(), static_cast<Eigen::Index>(n), 3);
  mesh.faces.resize(static_cast<Eigen::Index>(corner_lines.size()), 3);
  for (size_t i = 0; i < corners.size(); ++i) {
    if (corners[i] < 0 || corners[i] >= n)
      throw_input_error(path, corner_lines[i / 3],
                        "face refers to vertex " + std::to_string(corners[i] + 1) + " (1-based) but the file has " +
                            std::to_string(n) + " vertices");
    mesh.faces.data()[i] = static_cast<int>(corners[i]);
  }
  return mesh;
}

}  // namespace cm::io
