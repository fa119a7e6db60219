#include "coil/base64_zlib.h"

#include <cstring>
#include <stdexcept>

#include "core/base64_zlib.h"

namespace cm::coil {

static_assert(sizeof(double) == 8, "float64 arrays need 8-byte doubles");
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the .tcd float64 codec assumes a little-endian host"
#endif

std::vector<double> decode_base64_zlib_doubles(const std::string& text, size_t max_values) {
  const std::string bytes = zlib_inflate(base64_decode(text), max_values * 8);
  if (bytes.size() % 8 != 0)
    throw std::invalid_argument("decompressed size " + std::to_string(bytes.size()) +
                                " bytes is not a multiple of 8 (float64)");
  std::vector<double> values(bytes.size() / 8);
  if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

std::string encode_base64_zlib_doubles(const std::vector<double>& values) {
  return base64_encode(
      zlib_deflate(std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double))));
}

}  // namespace cm::coil
