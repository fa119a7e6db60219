// Coil validation at every boundary (issue 10, classes 4 and 6): non-finite or overflowing
// geometry and weights, empty and zero-current coils, generator sizes and .tcd zlib bombs are
// InputErrors naming the file or generator, the element and the limit.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "coil/base64_zlib.h"
#include "coil/coil_ccd.h"
#include "coil/coil_json.h"
#include "coil/coil_tcd.h"
#include "coil/generators.h"
#include "coil_test_util.h"
#include "core/limits.h"

namespace cm::coil {
namespace {

using nlohmann::json;
using test::expect_input_error;
using test::write_temp;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Coil ring_coil() {
  Coil c;
  c.rings.push_back({Eigen::Vector3d(0, 0, -5), Eigen::Vector3d(0, 0, 1), 20.0, 1.0});
  c.segments.push_back({Eigen::Vector3d(0, 0, -5), Eigen::Vector3d(10, 0, -5), 2.0});
  c.dipoles.push_back({Eigen::Vector3d(1, 2, -3), Eigen::Vector3d(0, 0, 1e-3)});
  return c;
}

TEST(CoilValidation, AcceptsOrdinaryCoilsAndNamesTheBadElement) {
  EXPECT_NO_THROW(validate_coil(ring_coil(), "c.json"));
  Coil c = ring_coil();
  c.segments[0].b.z() = kNaN;
  expect_input_error([&] { validate_coil(c, "c.tcd"); }, {"c.tcd", "segment 0 end z", "nan"});
  c = ring_coil();
  c.rings[0].weight = 1e308;
  expect_input_error([&] { validate_coil(c, "c.json"); }, {"ring 0 weight", "1e+308", "limit"});
  c = ring_coil();
  c.dipoles[0].position.x() = 1e300;
  expect_input_error([&] { validate_coil(c, "c.ccd"); }, {"dipole 0 position x", "beyond the limit"});
  c = ring_coil();
  c.dipoles[0].moment.y() = std::numeric_limits<double>::infinity();
  expect_input_error([&] { validate_coil(c, "c.ccd"); }, {"dipole 0 moment", "inf"});
  expect_input_error([&] { validate_coil(Coil{}, "empty.json"); }, {"empty.json", "no elements"});
  c = ring_coil();
  c.rings[0].weight = 0;
  c.segments[0].weight = 0;
  c.dipoles[0].moment.setZero();
  expect_input_error([&] { validate_coil(c, "zero.json"); }, {"zero.json", "carries no current"});
}

TEST(CoilValidation, EveryReaderValidates) {
  const std::string head = R"({"format": "corticomap-coil", "version": 1, "elements": [)";
  expect_input_error([&] { read_coil_json(write_temp("empty.json", head + "]}")); }, {"empty.json", "no elements"});
  expect_input_error(
      [&] {
        read_coil_json(
            write_temp("w.json", head + R"({"type": "segment", "a": [0,0,0], "b": [1,0,0], "weight": 1e308}]})"));
      },
      {"w.json", "segment 0 weight", "limit"});
  expect_input_error(
      [&] {
        read_coil_json(
            write_temp("z.json", head + R"({"type": "segment", "a": [0,0,0], "b": [1,0,0], "weight": 0}]})"));
      },
      {"z.json", "carries no current"});
  expect_input_error([&] { read_ccd(write_temp("zero.ccd", "# header\n1\n0 0 0 0 0 0\n")); },
                     {"zero.ccd", "no current"});
  // .tcd arrays in base64 can hold NaN (JSON lists cannot).
  json doc;
  doc["coilElementList"] = {{{"type", 1},
                             {"points", encode_base64_zlib_doubles({0, 0, kNaN, 1, 2, 3})},
                             {"values", encode_base64_zlib_doubles({0, 0, 1e-6, 0, 0, 1e-6})}}};
  expect_input_error([&] { read_tcd(write_temp("nan.tcd", doc.dump())); }, {"nan.tcd", "dipole 0 position", "nan"});
}

// A zlib stream of `bytes` zero bytes (deflate compresses zeros ~1000:1).
std::string zeros_base64(size_t bytes) {
  z_stream zs{};
  deflateInit(&zs, 9);
  std::vector<unsigned char> zero(1 << 20, 0), out;
  std::vector<unsigned char> buf(1 << 16);
  for (size_t done = 0; done < bytes;) {
    const size_t n = std::min(zero.size(), bytes - done);
    done += n;
    zs.next_in = zero.data();
    zs.avail_in = static_cast<uInt>(n);
    const int flush = done == bytes ? Z_FINISH : Z_NO_FLUSH;
    do {
      zs.next_out = buf.data();
      zs.avail_out = static_cast<uInt>(buf.size());
      deflate(&zs, flush);
      out.insert(out.end(), buf.begin(), buf.begin() + (buf.size() - zs.avail_out));
    } while (zs.avail_out == 0);
  }
  deflateEnd(&zs);
  // base64 via the codec's encoder on whole doubles is not possible for raw bytes; encode here.
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string s;
  size_t i = 0;
  for (; i + 2 < out.size(); i += 3) {
    const unsigned v = (out[i] << 16) | (out[i + 1] << 8) | out[i + 2];
    for (int k = 18; k >= 0; k -= 6) s += a[(v >> k) & 63];
  }
  if (out.size() - i == 1) s += std::string{a[out[i] >> 2], a[(out[i] & 3) << 4], '=', '='};
  if (out.size() - i == 2)
    s += std::string{a[out[i] >> 2], a[((out[i] & 3) << 4) | (out[i + 1] >> 4)], a[(out[i + 1] & 15) << 2], '='};
  return s;
}

TEST(CoilValidation, DecompressionStopsAtTheDeclaredSize) {
  const std::string mb = zeros_base64(1 << 20);  // 1 MiB of zeros: 131072 doubles
  EXPECT_EQ(decode_base64_zlib_doubles(mb).size(), 131072u);
  EXPECT_EQ(decode_base64_zlib_doubles(mb, 131072).size(), 131072u);
  try {
    decode_base64_zlib_doubles(mb, 1000);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than 8000 bytes"), std::string::npos) << e.what();
  }
  // A .tcd whose 'points' inflate beyond limits::kMaxTcdArrayBytes (a zlib bomb, ~60 kB on disk).
  json doc;
  doc["coilElementList"] = {{{"type", 1},
                             {"points", zeros_base64(limits::kMaxTcdArrayBytes + (1 << 20))},
                             {"values", encode_base64_zlib_doubles({0, 0, 1})}}};
  expect_input_error([&] { read_tcd(write_temp("bomb.tcd", doc.dump())); },
                     {"bomb.tcd", "coilElementList[0], key 'points'", "decompresses to more than"});
  // 'values' may not hold more rows than 'points'.
  doc["coilElementList"][0]["points"] = encode_base64_zlib_doubles({0, 0, -1});
  doc["coilElementList"][0]["values"] = zeros_base64(1 << 20);
  expect_input_error([&] { read_tcd(write_temp("bomb2.tcd", doc.dump())); }, {"key 'values'", "more than 24 bytes"});
}

TEST(CoilValidation, GeneratorSizesAreBoundedBeforeAllocation) {
  ConcentricParams c;
  c.turns = 1000000000;
  expect_input_error([&] { concentric_coil(c); }, {"layers x turns", "1e+09", "limit of 2000000"});
  SpiralParams s;
  s.points_per_turn = 100000000;
  expect_input_error([&] { spiral_coil(s); }, {"points_per_turn", "limit"});
  s = SpiralParams{};
  s.turns = 1e9;
  expect_input_error([&] { spiral_coil(s); }, {"limit"});
  AngledFigure8Params a;
  a.points_per_turn = 100000000;
  expect_input_error([&] { angled_figure8_coil(a); }, {"points_per_turn", "limit"});
  s = SpiralParams{};
  s.z = kNaN;
  expect_input_error([&] { spiral_coil(s); }, {"coil generator spiral", "nan"});
}

}  // namespace
}  // namespace cm::coil
