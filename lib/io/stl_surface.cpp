#include "io/stl_surface.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "core/input_error.h"
#include "core/limits.h"

namespace cm::io {
namespace {

using Corner = std::array<float, 3>;

// Merges corners into vertices as vtkSTLReader (with its default vtkMergePoints locator) does.
class CornerMerger {
 public:
  void add_triangle(const Corner& a, const Corner& b, const Corner& c) {
    const int i = id(a), j = id(b), k = id(c);
    if (i != j && i != k && j != k) faces_.insert(faces_.end(), {i, j, k});
  }

  TriangleMesh mesh() const {
    TriangleMesh m;
    m.vertices.resize(static_cast<Eigen::Index>(vertices_.size()), 3);
    for (size_t v = 0; v < vertices_.size(); ++v)
      for (int d = 0; d < 3; ++d) m.vertices(static_cast<Eigen::Index>(v), d) = vertices_[v][d];
    m.faces = Eigen::Map<const MeshFaces>(faces_.data(), static_cast<Eigen::Index>(faces_.size() / 3), 3);
    return m;
  }

 private:
  using Key = std::array<uint32_t, 3>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint64_t h = 1469598103934665603ULL;
      for (uint32_t w : k) h = (h ^ w) * 1099511628211ULL;
      return static_cast<size_t>(h);
    }
  };

  int id(const Corner& c) {
    Key key;
    for (int d = 0; d < 3; ++d) {
      const float v = c[d] == 0.0f ? 0.0f : c[d];  // -0 == 0 as floats: one vertex (the first seen)
      std::memcpy(&key[d], &v, sizeof v);
    }
    const auto [it, inserted] = ids_.try_emplace(key, static_cast<int>(vertices_.size()));
    if (inserted) vertices_.push_back(c);
    return it->second;
  }

  std::unordered_map<Key, int, KeyHash> ids_;
  std::vector<Corner> vertices_;
  std::vector<int> faces_;
};

unsigned long long file_size(std::ifstream& f) {
  f.seekg(0, std::ios::end);
  const auto size = static_cast<unsigned long long>(f.tellg());
  f.seekg(0);
  return size;
}

// Text as an error message shows it: without surrounding blanks, at most 40 characters, control and
// non-ASCII bytes as '?'.
std::string shown(std::string token) {
  const char* blanks = " \t\r\n\v\f";
  token.erase(0, std::min(token.size(), token.find_first_not_of(blanks)));
  token.erase(token.find_last_not_of(blanks) + 1);
  std::string s = token.substr(0, 40);
  for (char& ch : s)
    if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
  return token.size() > 40 ? s + "..." : s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// One number as vtkSTLReader parses it (strtof), but the whole token must be the number.
bool parse_float(const std::string& token, float& value) {
  const char* s = token.c_str();
  char* end = nullptr;
  value = std::strtof(s, &end);
  return end != s && *end == '\0';
}

TriangleMesh read_ascii(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path, 0, "cannot open STL file");
  CornerMerger merger;
  enum class Expect { solid, facet, outer_loop, vertex, endloop, endfacet };
  Expect expect = Expect::solid;
  const char* const expected_text[] = {
      "'solid'", "'facet normal ni nj nk' or 'endsolid'", "'outer loop'", "'vertex x y z'", "'endloop'", "'endfacet'"};
  std::array<Corner, 3> corners{};
  int n_corners = 0;
  size_t n_facets = 0;
  long line = 0;
  std::string text;
  while (std::getline(f, text)) {
    ++line;
    std::istringstream in(text);
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    if (tokens.empty()) continue;
    const std::string key = lower(tokens[0]);
    auto fail = [&](const std::string& what) {
      throw_input_error(path, line,
                        "expected " + std::string(expected_text[static_cast<int>(expect)]) + ", found '" + shown(text) +
                            "'" + (what.empty() ? "" : " (" + what + ")"));
    };
    auto only = [&](size_t n) {
      if (tokens.size() != n) fail("unexpected text after '" + shown(tokens[n - 1]) + "'");
    };
    switch (expect) {
      case Expect::solid:
        if (key != "solid") fail("");
        expect = Expect::facet;
        break;
      case Expect::facet:
        if (key == "endsolid") {
          expect = Expect::solid;
        } else if (key == "color") {
          // an optional colour line before a facet (some exporters), as vtkSTLReader accepts it
        } else if (key == "facet") {
          float n = 0;
          if (tokens.size() != 5 || lower(tokens[1]) != "normal" || !parse_float(tokens[2], n) ||
              !parse_float(tokens[3], n) || !parse_float(tokens[4], n))
            fail("a facet line is 'facet normal' and three numbers");
          if (++n_facets > limits::kMaxMeshFaces)
            throw_input_error(path, line, "more than " + std::to_string(limits::kMaxMeshFaces) + " facets");
          expect = Expect::outer_loop;
        } else {
          fail("");
        }
        break;
      case Expect::outer_loop:
        if (key != "outer" || tokens.size() < 2 || lower(tokens[1]) != "loop") fail("");
        only(2);
        expect = Expect::vertex;
        break;
      case Expect::vertex: {
        if (key != "vertex") fail(n_corners == 0 ? "" : "a facet has three vertices");
        if (tokens.size() != 4) fail("a vertex line has three coordinates");
        Corner& c = corners[size_t(n_corners)];
        for (int d = 0; d < 3; ++d)
          if (!parse_float(tokens[size_t(d) + 1], c[size_t(d)]) || !std::isfinite(c[size_t(d)]))
            throw_input_error(path, line,
                              "vertex coordinate '" + shown(tokens[size_t(d) + 1]) +
                                  "' is not a finite number (STL coordinates are float32: |x| < 3.4e38)");
        if (++n_corners == 3) {
          merger.add_triangle(corners[0], corners[1], corners[2]);
          n_corners = 0;
          expect = Expect::endloop;
        }
        break;
      }
      case Expect::endloop:
        if (key != "endloop") fail("a facet has three vertices");
        only(1);
        expect = Expect::endfacet;
        break;
      case Expect::endfacet:
        if (key != "endfacet") fail("");
        only(1);
        expect = Expect::facet;
        break;
    }
  }
  if (f.bad()) throw_input_error(path, line, "read error");
  if (expect != Expect::solid)
    throw_input_error(
        path, line,
        "file ends where " + std::string(expected_text[static_cast<int>(expect)]) + " was expected (truncated?)");
  return merger.mesh();
}

TriangleMesh read_binary(const std::string& path, std::ifstream& f, unsigned long long size) {
  char head[84] = {};
  f.read(head, sizeof head);
  if (size < 84)
    throw_input_error(path, 0,
                      "STL file of " + std::to_string(size) +
                          " bytes: too short for a binary STL header (84 bytes) and not ASCII STL");
  uint32_t count = 0;
  std::memcpy(&count, head + 80, 4);  // little-endian, as the format defines (hosts here are little-endian)
  const unsigned long long need = 84ULL + 50ULL * count;
  if (need != size)
    throw_input_error(path, 0,
                      "binary STL declares " + std::to_string(count) + " triangles (" + std::to_string(need) +
                          " bytes) but the file has " + std::to_string(size) + " bytes" +
                          (size < need ? " (truncated?)" : " (trailing data or a wrong count)"));
  if (count > limits::kMaxMeshFaces)
    throw_input_error(path, 0,
                      "binary STL declares " + std::to_string(count) + " triangles, more than the limit of " +
                          std::to_string(limits::kMaxMeshFaces));
  CornerMerger merger;
  std::vector<char> block;
  const uint32_t per_block = 65536;
  for (uint32_t first = 0; first < count; first += per_block) {
    const uint32_t n = std::min(per_block, count - first);
    block.resize(size_t(n) * 50);
    if (!f.read(block.data(), static_cast<std::streamsize>(block.size())))
      throw_input_error(path, 0, "read error at triangle " + std::to_string(first + 1));
    for (uint32_t t = 0; t < n; ++t) {
      float v[9];
      std::memcpy(v, block.data() + size_t(t) * 50 + 12, sizeof v);  // after the normal (unused)
      for (float x : v)
        if (!std::isfinite(x))
          throw_input_error(path, 0,
                            "triangle " + std::to_string(first + t + 1) + " (of " + std::to_string(count) +
                                ") has a non-finite vertex coordinate");
      merger.add_triangle({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]});
    }
  }
  return merger.mesh();
}

}  // namespace

TriangleMesh read_stl_surface(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path, 0, "cannot open STL file");
  const unsigned long long size = file_size(f);
  std::string start(1024, '\0');
  f.read(&start[0], static_cast<std::streamsize>(start.size()));
  start.resize(size_t(f.gcount()));
  f.clear();
  f.seekg(0);
  bool binary_size = false;
  if (start.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, start.data() + 80, 4);
    binary_size = 84ULL + 50ULL * count == size;
  }
  const bool ascii = !binary_size && start.compare(0, 5, "solid") == 0 &&
                     (start.find("facet") != std::string::npos || start.find("endsolid") != std::string::npos);
  return ascii ? read_ascii(path) : read_binary(path, f, size);
}

}  // namespace cm::io
