#pragma once
// Float64 arrays as SimNIBS .tcd files store them: the little-endian bytes of the doubles,
// zlib-compressed, then base64-encoded (Python: base64.b64encode(zlib.compress(a.tobytes()))),
// with the codec of core/base64_zlib.h.
#include <string>
#include <vector>

#include "core/limits.h"

namespace cm::coil {

// Decodes base64 text to the doubles it holds, at most max_values of them: decompression stops as
// soon as the output would exceed 8 * max_values bytes (so a zlib bomb costs no more memory than
// the array it may declare). Throws std::invalid_argument with a short reason (bad base64
// character, corrupt zlib stream, byte count not a multiple of 8, more than max_values values);
// callers add the file and key to the message.
std::vector<double> decode_base64_zlib_doubles(const std::string& text,
                                               size_t max_values = limits::kMaxTcdArrayBytes / 8);

// The inverse: zlib-compresses the doubles' bytes and base64-encodes them (with '=' padding).
std::string encode_base64_zlib_doubles(const std::vector<double>& values);

}  // namespace cm::coil
