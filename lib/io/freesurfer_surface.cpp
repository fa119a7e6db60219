#include "io/freesurfer_surface.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/input_error.h"

namespace cm::io {
namespace {

std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path, 0, "cannot open file (expected a readable FreeSurfer surface)");
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(f), {});
}

uint32_t big_endian_u32(const unsigned char* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

float big_endian_f32(const unsigned char* p) {
  const uint32_t u = big_endian_u32(p);
  float x;
  std::memcpy(&x, &u, 4);
  return x;
}

}  // namespace

bool is_freesurfer_surface(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char magic[3] = {0, 0, 0};
  f.read(reinterpret_cast<char*>(magic), 3);
  return f && magic[0] == 0xFF && magic[1] == 0xFF && magic[2] == 0xFE;
}

TriangleMesh read_freesurfer_surface(const std::string& path) {
  const std::vector<unsigned char> bytes = read_bytes(path);
  if (bytes.size() < 3 || bytes[0] != 0xFF || bytes[1] != 0xFF)
    throw_input_error(path, 0, "not a FreeSurfer surface (expected magic number 0xFFFFFE)");
  if (bytes[2] == 0xFF)
    throw_input_error(path, 0, "FreeSurfer quad surface (magic 0xFFFFFF); expected a triangle surface (0xFFFFFE)");
  if (bytes[2] != 0xFE) throw_input_error(path, 0, "not a FreeSurfer surface (expected magic number 0xFFFFFE)");
  // The comment line ends with "\n\n".
  size_t pos = 3;
  while (pos + 1 < bytes.size() && !(bytes[pos] == '\n' && bytes[pos + 1] == '\n')) ++pos;
  pos += 2;
  if (pos + 8 > bytes.size())
    throw_input_error(path, 0, "FreeSurfer surface truncated in the header (expected comment line, then counts)");
  const uint32_t nv = big_endian_u32(&bytes[pos]), nf = big_endian_u32(&bytes[pos + 4]);
  pos += 8;
  const uint64_t need = 12ull * nv + 12ull * nf;
  if (nv > (1u << 30) || nf > (1u << 30) || bytes.size() - pos < need)
    throw_input_error(path, 0,
                      "FreeSurfer surface declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                          " faces but holds only " + std::to_string(bytes.size() - pos) + " data bytes (expected " +
                          std::to_string(need) + ")");
  TriangleMesh mesh;
  mesh.vertices.resize(nv, 3);
  for (uint32_t i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k, pos += 4) mesh.vertices(i, k) = big_endian_f32(&bytes[pos]);
  mesh.faces.resize(nf, 3);
  for (uint32_t i = 0; i < nf; ++i)
    for (int k = 0; k < 3; ++k, pos += 4) mesh.faces(i, k) = static_cast<int32_t>(big_endian_u32(&bytes[pos]));
  return mesh;
}

}  // namespace cm::io
