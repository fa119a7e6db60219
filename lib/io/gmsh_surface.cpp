#include "io/gmsh_surface.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "core/input_error.h"

namespace cm::io {
namespace {

// Nodes per element of the gmsh element types (gmsh reference manual, "MSH file format").
int nodes_of_type(int type) {
  static const std::map<int, int> n = {
      {1, 2},   {2, 3},   {3, 4},   {4, 4},  {5, 8},  {6, 6},   {7, 5},   {8, 3},   {9, 6},   {10, 9},  {11, 10},
      {12, 27}, {13, 18}, {14, 14}, {15, 1}, {16, 8}, {17, 20}, {18, 15}, {19, 13}, {20, 9},  {21, 10}, {22, 12},
      {23, 15}, {24, 15}, {25, 21}, {26, 4}, {27, 5}, {28, 6},  {29, 20}, {30, 35}, {31, 56}, {92, 64}, {93, 125}};
  auto it = n.find(type);
  return it == n.end() ? -1 : it->second;
}

struct Triangles {
  std::unordered_map<long, Eigen::Vector3d> nodes;
  std::vector<long> order;               // node ids in file order
  std::vector<std::array<long, 3>> tri;  // node ids
  std::vector<int> tag;
};

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw_input_error(path, 0, "cannot open the gmsh file");
  }

  Triangles read(bool with_nodes) {
    Triangles t;
    expect_line("$MeshFormat");
    std::string fmt = line();
    std::istringstream f(fmt);
    std::string version;
    int file_type = -1, data_size = 0;
    if (!(f >> version >> file_type >> data_size)) fail("$MeshFormat: expected 'version file-type data-size'");
    if (version.compare(0, 2, "2.") != 0)
      fail("gmsh format " + version +
           " is not supported: save it as version 2.2 (gmsh -format msh22, or meshio "
           "file_format='gmsh22'; SimNIBS writes 2.2)");
    if (data_size != 8) fail("$MeshFormat: data-size " + std::to_string(data_size) + " (expected 8, doubles)");
    binary_ = file_type == 1;
    if (binary_) {
      int32_t one = 0;
      raw(&one, 4);
      if (one != 1)
        fail("binary marker is not 1 in this machine's byte order (a file from a machine of the other endianness)");
      line();  // rest of that line
    }
    expect_line("$EndMeshFormat");
    bool have_nodes = false, have_elements = false;
    while (true) {
      std::string s;
      if (!next_line(s)) break;
      if (s.empty()) continue;
      if (s == "$Nodes" || s == "$NOD") {
        read_nodes(t, with_nodes);
        have_nodes = true;
      } else if (s == "$Elements" || s == "$ELM") {
        read_elements(t);
        have_elements = true;
      } else if (s[0] == '$') {
        skip_section(s.substr(1));
      } else {
        fail("expected a $Section line, found '" + s.substr(0, 40) + "'");
      }
    }
    if (!have_nodes || !have_elements) fail("no $Nodes or no $Elements section");
    return t;
  }

 private:
  [[noreturn]] void fail(const std::string& msg) { throw_input_error(path_, line_no_, msg); }

  bool next_line(std::string& s) {
    if (!std::getline(in_, s)) return false;
    ++line_no_;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return true;
  }
  std::string line() {
    std::string s;
    if (!next_line(s)) fail("unexpected end of file");
    return s;
  }
  void expect_line(const std::string& want) {
    std::string s = line();
    if (s != want) fail("expected '" + want + "', found '" + s.substr(0, 40) + "'");
  }
  void raw(void* dst, size_t n) {
    in_.read(static_cast<char*>(dst), static_cast<std::streamsize>(n));
    if (static_cast<size_t>(in_.gcount()) != n) fail("binary data ends early");
  }
  // Refuses a binary block that declares more bytes than the file has left, before anything is
  // allocated for it (a header with 2^31 tags per element asked for gigabytes; fuzzing found it).
  void require_bytes_left(double n) {
    const std::streampos here = in_.tellg();
    in_.seekg(0, std::ios::end);
    const double left = double(in_.tellg() - here);
    in_.seekg(here);
    if (n > left) {
      char msg[128];
      std::snprintf(msg, sizeof msg, "binary data ends early (a block declares %.0f bytes, the file has %.0f left)", n,
                    left);
      fail(msg);
    }
  }
  long count(const std::string& what) {
    const std::string s = line();
    char* end = nullptr;
    const long n = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || n < 0) fail(what + ": expected a count, found '" + s.substr(0, 40) + "'");
    return n;
  }
  void end_section(const std::string& name) {
    std::string s = line();
    if (binary_ && s.empty()) s = line();  // the newline after binary data
    if (s != "$End" + name) fail("expected '$End" + name + "', found '" + s.substr(0, 40) + "'");
  }
  void skip_section(const std::string& name) {
    std::string s;
    while (next_line(s))
      if (s == "$End" + name) return;
    fail("section $" + name + " has no $End" + name);
  }

  void read_nodes(Triangles& t, bool keep) {
    const long n = count("$Nodes");
    for (long i = 0; i < n; ++i) {
      long id;
      Eigen::Vector3d p;
      if (binary_) {
        int32_t id32;
        raw(&id32, 4);
        raw(p.data(), 24);
        id = id32;
      } else {
        const std::string s = line();
        std::istringstream ls(s);
        if (!(ls >> id >> p.x() >> p.y() >> p.z())) fail("$Nodes: expected 'id x y z'");
      }
      if (keep) {
        if (!t.nodes.emplace(id, p).second) fail("$Nodes: node " + std::to_string(id) + " appears twice");
        t.order.push_back(id);
      }
    }
    end_section("Nodes");
  }

  void add(Triangles& t, int type, const int* tags, int ntags, const long* nodes) {
    if (type != 2) return;
    t.tri.push_back({nodes[0], nodes[1], nodes[2]});
    t.tag.push_back(ntags > 0 ? tags[0] : 0);
  }

  void read_elements(Triangles& t) {
    const long n = count("$Elements");
    if (!binary_) {
      std::vector<long> v;
      for (long i = 0; i < n; ++i) {
        const std::string s = line();
        std::istringstream ls(s);
        v.clear();
        long x;
        while (ls >> x) v.push_back(x);
        if (v.size() < 3) fail("$Elements: expected 'id type ntags tags... nodes...'");
        const int type = static_cast<int>(v[1]), ntags = static_cast<int>(v[2]);
        const int nn = nodes_of_type(type);
        if (nn < 0) fail("$Elements: unknown element type " + std::to_string(type));
        const long needed = 3L + ntags + nn;  // in long: a huge tag count must not overflow int
        if (ntags < 0 || v.size() != static_cast<size_t>(needed))
          fail("$Elements: element " + std::to_string(v[0]) + " of type " + std::to_string(type) + " needs " +
               std::to_string(needed) + " numbers, found " + std::to_string(v.size()));
        std::vector<int> tags(v.begin() + 3, v.begin() + 3 + ntags);
        add(t, type, tags.data(), ntags, v.data() + 3 + ntags);
      }
    } else {
      long done = 0;
      std::vector<int32_t> buf;
      std::vector<long> nodes;
      while (done < n) {
        int32_t head[3];
        raw(head, 12);
        const int type = head[0], count = head[1], ntags = head[2];
        const int nn = nodes_of_type(type);
        if (nn < 0) fail("$Elements: unknown element type " + std::to_string(type));
        if (count <= 0 || ntags < 0 || done + count > n) fail("$Elements: bad binary block header");
        const size_t per = 1 + size_t(ntags) + size_t(nn);
        require_bytes_left(4.0 * double(per) * double(count));
        buf.resize(per * size_t(count));
        raw(buf.data(), 4 * buf.size());
        nodes.resize(size_t(nn));
        for (int e = 0; e < count; ++e) {
          const int32_t* el = buf.data() + per * size_t(e);
          for (int k = 0; k < nn; ++k) nodes[k] = el[1 + ntags + k];
          std::vector<int> tags(el + 1, el + 1 + ntags);
          add(t, type, tags.data(), ntags, nodes.data());
        }
        done += count;
      }
    }
    end_section("Elements");
  }

  std::string path_;
  std::ifstream in_;
  long line_no_ = 0;
  bool binary_ = false;
};

std::string tag_list(const std::map<int, size_t>& tags) {
  if (tags.empty()) return "none (the file has no triangles)";
  std::string s;
  for (const auto& [t, n] : tags)
    s += (s.empty() ? "" : ", ") + std::to_string(t) + " (" + std::to_string(n) + " triangles)";
  return s;
}

}  // namespace

std::map<int, size_t> gmsh_triangle_tags(const std::string& path) {
  const Triangles t = Reader(path).read(false);
  std::map<int, size_t> out;
  for (int g : t.tag) ++out[g];
  return out;
}

TriangleMesh read_gmsh_surface(const std::string& path, int tag) {
  const Triangles t = Reader(path).read(true);
  std::map<int, size_t> tags;
  for (int g : t.tag) ++tags[g];
  if (!tags.count(tag))
    throw_input_error(path, 0,
                      "no triangles with tag " + std::to_string(tag) + "; triangle tags present: " + tag_list(tags) +
                          " (SimNIBS: 1001 white matter, 1002 grey matter, 1005 skin)");
  std::unordered_map<long, int> index;  // node id -> vertex, in node file order
  std::vector<char> used;
  std::unordered_map<long, size_t> pos;
  for (size_t i = 0; i < t.order.size(); ++i) pos[t.order[i]] = i;
  used.assign(t.order.size(), 0);
  for (size_t f = 0; f < t.tri.size(); ++f) {
    if (t.tag[f] != tag) continue;
    for (long id : t.tri[f]) {
      auto it = pos.find(id);
      if (it == pos.end())
        throw_input_error(path, 0,
                          "triangle " + std::to_string(f + 1) + " uses node " + std::to_string(id) +
                              ", which $Nodes does not define");
      used[it->second] = 1;
    }
  }
  TriangleMesh m;
  int nv = 0;
  for (size_t i = 0; i < used.size(); ++i) nv += used[i];
  m.vertices.resize(nv, 3);
  int k = 0;
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i]) {
      index[t.order[i]] = k;
      m.vertices.row(k++) = t.nodes.at(t.order[i]).transpose();
    }
  m.faces.resize(static_cast<Eigen::Index>(tags[tag]), 3);
  Eigen::Index r = 0;
  for (size_t f = 0; f < t.tri.size(); ++f)
    if (t.tag[f] == tag) {
      for (int c = 0; c < 3; ++c) m.faces(r, c) = index.at(t.tri[f][c]);
      ++r;
    }
  return m;
}

int parse_gmsh_tag(const std::string& name) {
  static const std::map<std::string, int> named = {
      {"wm", 1001}, {"gm", 1002}, {"csf", 1003}, {"bone", 1004}, {"skin", 1005}};
  auto it = named.find(name);
  if (it != named.end()) return it->second;
  char* end = nullptr;
  const long v = std::strtol(name.c_str(), &end, 10);
  if (name.empty() || *end != '\0' || v < 0 || v > 1000000000)
    throw InputError("gmsh surface tag '" + name + "': expected a number or one of wm, gm, csf, bone, skin");
  return static_cast<int>(v);
}

}  // namespace cm::io
