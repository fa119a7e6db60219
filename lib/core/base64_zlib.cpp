#include "core/base64_zlib.h"

#include <zlib.h>

#include <cctype>
#include <cstring>
#include <stdexcept>

namespace cm {
namespace {

const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;  // '-' and '_': the URL-safe alphabet
  if (c == '/' || c == '_') return 63;
  return -1;
}

}  // namespace

std::string base64_decode(const std::string& text) {
  std::string out;
  out.reserve(text.size() * 3 / 4);
  unsigned buffer = 0;
  int bits = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '=' || std::isspace(static_cast<unsigned char>(c))) continue;
    int v = base64_value(c);
    if (v < 0)
      throw std::invalid_argument("not base64: character '" + std::string(1, c) + "' at offset " + std::to_string(i));
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buffer >> bits) & 0xFF));
    }
  }
  return out;
}

std::string base64_encode(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                 static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(n >> s) & 63]);
  }
  size_t rest = bytes.size() - i;
  if (rest > 0) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out.push_back(kAlphabet[(n >> 18) & 63]);
    out.push_back(kAlphabet[(n >> 12) & 63]);
    out.push_back(rest == 2 ? kAlphabet[(n >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::string zlib_inflate(const std::string& compressed, size_t max_bytes) {
  z_stream zs;
  std::memset(&zs, 0, sizeof(zs));
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw std::runtime_error("zlib inflateInit failed");  // zlib or gzip
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  zs.avail_in = static_cast<uInt>(compressed.size());
  std::string out;
  char chunk[1 << 16];
  int rc = Z_OK;
  while (rc == Z_OK) {
    zs.next_out = reinterpret_cast<Bytef*>(chunk);
    zs.avail_out = sizeof(chunk);
    rc = inflate(&zs, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) break;
    const size_t produced = sizeof(chunk) - zs.avail_out;
    if (out.size() + produced > max_bytes) {
      inflateEnd(&zs);
      throw std::invalid_argument("decompresses to more than " + std::to_string(max_bytes) + " bytes (" +
                                  std::to_string(max_bytes / 8) + " float64 values, the most this array may hold)");
    }
    out.append(chunk, produced);
  }
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) throw std::invalid_argument("corrupt or truncated zlib data");
  return out;
}

std::string zlib_deflate(const std::string& bytes) {
  const auto* src = reinterpret_cast<const Bytef*>(bytes.data());
  const uLong src_len = static_cast<uLong>(bytes.size());
  uLongf dst_len = compressBound(src_len);
  std::string compressed(dst_len, '\0');
  if (compress(reinterpret_cast<Bytef*>(&compressed[0]), &dst_len, src, src_len) != Z_OK)
    throw std::runtime_error("zlib compress failed");
  compressed.resize(dst_len);
  return compressed;
}

}  // namespace cm
