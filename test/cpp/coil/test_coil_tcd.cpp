// SimNIBS .tcd: fixtures written here, as nested lists and as base64-zlib float64 (decoded
// against a string Python produced: base64.b64encode(zlib.compress(a.tobytes()))), with
// deformations (checked against rotations worked out by hand) and line elements.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "coil/base64_zlib.h"
#include "coil/coil_tcd.h"
#include "coil/load_coil.h"
#include "coil_test_util.h"

namespace cm::coil {
namespace {

using nlohmann::json;
using test::expect_input_error;
using test::write_temp;

const std::vector<double> kPythonValues = {1.0, -2.5, 3e-7, 0.0, 1e300, -0.125};

TEST(Base64Zlib, DecodesWhatNumpyAndZlibWrote) {
  EXPECT_EQ(decode_base64_zlib_doubles("eJxjYACBD/ZgioHlQFkz75evilPsGKBgTilDh80T8zoI78B+AOcFCsM="), kPythonValues);
  EXPECT_EQ(decode_base64_zlib_doubles("eJxjYACBD_ZgioHlQFkz75evilPsGKBgTilDh80T8zoI78B-AOcFCsM="), kPythonValues);
  std::vector<double> many;
  for (int i = 0; i < 100000; ++i) many.push_back(std::sin(i * 0.37) * 1e3);
  EXPECT_EQ(decode_base64_zlib_doubles(encode_base64_zlib_doubles(many)), many);
  EXPECT_TRUE(decode_base64_zlib_doubles(encode_base64_zlib_doubles({})).empty());
  EXPECT_THROW(decode_base64_zlib_doubles("eJxj*YACBD"), std::invalid_argument);
  EXPECT_THROW(decode_base64_zlib_doubles("AAAAAAAA"), std::invalid_argument);
}

json array3(const std::vector<Eigen::Vector3d>& rows, bool base64) {
  if (base64) {
    std::vector<double> flat;
    for (const auto& r : rows) flat.insert(flat.end(), {r.x(), r.y(), r.z()});
    return encode_base64_zlib_doubles(flat);
  }
  json a = json::array();
  for (const auto& r : rows) a.push_back({r.x(), r.y(), r.z()});
  return a;
}

// Dipoles and line elements, one stimulator.
json simple_tcd(bool base64) {
  json doc;
  doc["name"] = "Test Coil";
  doc["brand"] = "Test Brand";
  doc["stimulatorList"] = {{{"name", "Stim"}, {"maxdIdt", 1.2222e8}}};
  doc["coilElementList"] = {{{"name", "dipoles"},
                             {"stimulator", 0},
                             {"type", 1},
                             {"points", array3({{1, 2, 3}, {-4, 5, -6}}, base64)},
                             {"values", array3({{1e-6, 0, 0}, {0, 0, -2e-6}}, base64)}},
                            {{"name", "lines"},
                             {"stimulator", 0},
                             {"type", 2},
                             {"points", array3({{10, 0, -4}, {0, 10, -4}, {0, 0, 0}}, base64)},
                             {"values", array3({{0, 2, 0}, {-2, 0, 0}, {0, 0, 0}}, base64)}}};
  doc["coilModels"] = json::array({{{"points", json::array()}, {"faces", json::array()}}});
  return doc;
}

TEST(CoilTcd, ReadsDipolesAndLineElementsFromListsAndBase64Alike) {
  for (bool base64 : {false, true}) {
    SCOPED_TRACE(base64 ? "base64-zlib arrays" : "nested lists");
    std::string path = write_temp(base64 ? "b64.tcd" : "lists.tcd", simple_tcd(base64).dump(2));
    Coil c = load_coil(path);
    EXPECT_EQ(c.name, "Test Coil");
    EXPECT_NE(c.source.find("Test Brand"), std::string::npos);
    ASSERT_EQ(c.dipoles.size(), 2u);
    EXPECT_EQ(c.dipoles[1].position, Eigen::Vector3d(-4, 5, -6));
    EXPECT_EQ(c.dipoles[1].moment, Eigen::Vector3d(0, 0, -2e-6));
    // Line element p, v -> segment p - v/2 -> p + v/2; the zero-length one is dropped.
    ASSERT_EQ(c.segments.size(), 2u);
    EXPECT_EQ(c.segments[0].a, Eigen::Vector3d(10, -1, -4));
    EXPECT_EQ(c.segments[0].b, Eigen::Vector3d(10, 1, -4));
    EXPECT_EQ(c.segments[1].a, Eigen::Vector3d(1, 10, -4));
    EXPECT_EQ(c.segments[1].b, Eigen::Vector3d(-1, 10, -4));
    ASSERT_TRUE(c.didt_max.has_value());
    EXPECT_EQ(*c.didt_max, 1.2222e8);
    std::string notes;
    for (const auto& n : c.notes) notes += n + "\n";
    EXPECT_NE(notes.find("2 line elements"), std::string::npos) << notes;
    EXPECT_NE(notes.find("zero length dropped"), std::string::npos) << notes;
    EXPECT_NE(notes.find("casing"), std::string::npos) << notes;
  }
}

json deformed_tcd(const std::vector<int>& order) {
  json doc;
  doc["name"] = "deformed";
  doc["deformRangeList"] = {{{"initial", -5.0}, {"range", {-10, 0}}}};
  doc["deformList"] = {
      {{"type", "rot2p"}, {"initial", 90.0}, {"range", {0, 180}}, {"point1", {0, 0, 0}}, {"point2", {0, 2, 0}}},
      {{"type", "z"}, {"deformRange", 0}}};
  doc["coilElementList"] = {{{"type", 1},
                             {"deformations", order},
                             {"points", array3({{10, 0, 0}}, true)},
                             {"values", array3({{1, 0, 0}}, true)}},
                            {{"type", 2}, {"points", {{10, 0, 0}}}, {"values", {{0, 0, 4}}}}};
  return doc;
}

TEST(CoilTcd, AppliesDeformationsAtInitialValuesInListedOrder) {
  // +90 deg about +y maps (x, y, z) -> (z, y, -x); the "z" translation is -5 mm.
  Coil rt = parse_tcd(deformed_tcd({0, 1}).dump(), "rt.tcd");
  ASSERT_EQ(rt.dipoles.size(), 1u);
  EXPECT_LT((rt.dipoles[0].position - Eigen::Vector3d(0, 0, -15)).norm(), 1e-12);
  EXPECT_LT((rt.dipoles[0].moment - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);  // rotated, not moved
  Coil tr = parse_tcd(deformed_tcd({1, 0}).dump(), "tr.tcd");
  EXPECT_LT((tr.dipoles[0].position - Eigen::Vector3d(-5, 0, -10)).norm(), 1e-12);
  // The element without deformations is untouched.
  ASSERT_EQ(rt.segments.size(), 1u);
  EXPECT_EQ(rt.segments[0].a, Eigen::Vector3d(10, 0, -2));
  std::string notes;
  for (const auto& n : rt.notes) notes += n + "\n";
  EXPECT_NE(notes.find("rotation by 90 deg"), std::string::npos) << notes;
  EXPECT_NE(notes.find("translation along z by -5 mm"), std::string::npos) << notes;
  EXPECT_NE(notes.find("initial value"), std::string::npos) << notes;
  // The matrix itself: a rotation about an axis off the origin keeps points on the axis.
  Eigen::Matrix4d M = tcd_deformation_matrix("rot2p", 33.0, {1, 2, 3}, {1, 2, 9});
  Eigen::Vector4d on_axis(1, 2, 7, 1);
  EXPECT_LT((M * on_axis - on_axis).norm(), 1e-12);
}

json two_stimulator_tcd(double second_didt) {
  json doc;
  doc["stimulatorList"] = {{{"name", "A"}, {"maxdIdt", 1e8}}, {{"name", "B"}, {"maxdIdt", second_didt}}};
  doc["coilElementList"] = {
      {{"type", 1}, {"stimulator", 0}, {"points", {{0, 0, 0}}}, {"values", {{0, 0, 1}}}},
      {{"type", 1}, {"stimulator", 1}, {"points", {{1, 0, 0}, {2, 0, 0}}}, {"values", {{0, 0, 1}, {0, 0, 1}}}}};
  return doc;
}

TEST(CoilTcd, SeveralStimulators) {
  Coil all = parse_tcd(two_stimulator_tcd(2e8).dump(), "two.tcd");
  EXPECT_EQ(all.dipoles.size(), 3u);
  EXPECT_FALSE(all.didt_max.has_value());  // they differ
  std::string notes;
  for (const auto& n : all.notes) notes += n;
  EXPECT_NE(notes.find("all 2 stimulators"), std::string::npos) << notes;
  Coil same = parse_tcd(two_stimulator_tcd(1e8).dump(), "two.tcd");
  ASSERT_TRUE(same.didt_max.has_value());
  EXPECT_EQ(*same.didt_max, 1e8);
  TcdOptions second;
  second.stimulator = 1;
  Coil b = parse_tcd(two_stimulator_tcd(2e8).dump(), "two.tcd", second);
  EXPECT_EQ(b.dipoles.size(), 2u);
  EXPECT_EQ(*b.didt_max, 2e8);
  second.stimulator = 2;
  expect_input_error([&] { parse_tcd(two_stimulator_tcd(2e8).dump(), "two.tcd", second); },
                     {"two.tcd", "stimulator 2", "2 entries"});
}

TEST(CoilTcd, StimulatorOptionsAreCheckedAndDefaultToAll) {
  EXPECT_EQ(tcd_options(std::nullopt).stimulator, -1);
  EXPECT_EQ(tcd_options(1).stimulator, 1);
  EXPECT_EQ(parse_tcd(two_stimulator_tcd(2e8).dump(), "two.tcd", tcd_options(1)).dipoles.size(), 2u);
  expect_input_error([] { tcd_options(-1, "--stimulator"); }, {"--stimulator must be >= 0", "stimulatorList"});
}

TEST(CoilTcd, MalformedFilesNameTheElementAndKey) {
  auto err = [](json doc, std::initializer_list<const char*> parts) {
    std::string path = write_temp("bad.tcd", doc.dump());
    expect_input_error([&] { read_tcd(path); }, parts);
  };
  json d = simple_tcd(true);
  d["coilElementList"][1]["type"] = 3;
  err(d, {"bad.tcd", "coilElementList[1]", "data"});  // type 3: a sampled grid needs 'data' and 'affine'
  d["coilElementList"][1]["type"] = 4;
  err(d, {"bad.tcd", "coilElementList[1]", "found 4"});
  d = simple_tcd(true);
  d["coilElementList"][0]["points"] = "not*base64";
  err(d, {"coilElementList[0], key 'points'", "base64"});
  d = simple_tcd(false);
  d["coilElementList"][1]["values"].erase(0);
  err(d, {"coilElementList[1]", "3 rows", "'values' has 2"});
  d = simple_tcd(false);
  d["coilElementList"][0]["points"][1] = {1, 2};
  err(d, {"coilElementList[0], key 'points', row 1", "[x, y, z]"});
  d = deformed_tcd({0, 7});
  err(d, {"coilElementList[0], key 'deformations'", "deformList"});
  d = deformed_tcd({0});
  d["deformList"][0]["type"] = "shear";
  err(d, {"deformList[0], key 'type'", "rot2p"});
  d = simple_tcd(false);
  d["coilElementList"][0]["stimulator"] = 4;
  err(d, {"coilElementList[0], key 'stimulator'", "stimulatorList"});
  d = simple_tcd(false);
  d.erase("coilElementList");
  err(d, {"missing key 'coilElementList'"});
}

}  // namespace
}  // namespace cm::coil
