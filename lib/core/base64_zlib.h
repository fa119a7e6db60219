#pragma once
// The package's one base64 and zlib codec (SimNIBS .tcd arrays, GIFTI DataArrays, VTK XML):
// RFC 4648 base64 (standard and URL-safe alphabets on input, '=' padding on output) and zlib
// streams (zlib or gzip headers on input). Errors throw std::invalid_argument with a short reason;
// callers add the file and place to the message.
#include <string>

namespace cm {

// Decodes base64 text to bytes; '=' and white space are skipped. Throws for any other
// character outside the alphabets (naming it and its offset).
std::string base64_decode(const std::string& text);
std::string base64_encode(const std::string& bytes);

// Inflates a complete zlib (or gzip) stream; throws for corrupt or truncated data, and stops with
// an error as soon as the output would exceed max_bytes (zlib bombs cost no more than that).
std::string zlib_inflate(const std::string& compressed, size_t max_bytes = size_t(-1));
// Compresses bytes into one zlib stream (default level).
std::string zlib_deflate(const std::string& bytes);

}  // namespace cm
