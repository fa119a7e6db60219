// corticomap coil JSON: exact round trip, polyline expansion, and errors naming element and key.
#include <gtest/gtest.h>

#include "coil/coil_json.h"
#include "coil/load_coil.h"
#include "coil_test_util.h"

namespace cm::coil {
namespace {

using test::expect_input_error;
using test::write_temp;

Coil sample_coil() {
  Coil c;
  c.name = "sample \"quoted\" name";
  c.source = "unit test";
  c.didt_max = 1.479e8;
  c.notes = {"first note", "second note"};
  // An open chain of 3 segments, a closed square, a lone segment with another weight.
  Eigen::Vector3d p[4] = {{0.1, 0.2, -0.3}, {10.0 / 3.0, 1e-7, -2}, {-5, 7.25, 0}, {1e5, -3, 2}};
  for (int i = 0; i < 3; ++i) c.segments.push_back({p[i], p[i + 1], 2.0});
  Eigen::Vector3d q[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 4; ++i) c.segments.push_back({q[i], q[(i + 1) % 4], -1.0});
  c.segments.push_back({{3, 3, 3}, {4, 4, 4}, 0.5});
  c.rings.push_back({{1, 2, 3}, Eigen::Vector3d(0.6, 0, 0.8), 12.5, -3.0});
  c.dipoles.push_back({{-1, -2, -3}, {1e-5, 2e-5, -3e-5}});
  return c;
}

void expect_same(const Coil& a, const Coil& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.didt_max, b.didt_max);
  EXPECT_EQ(a.notes, b.notes);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(a.segments[i].a, b.segments[i].a) << i;
    EXPECT_EQ(a.segments[i].b, b.segments[i].b) << i;
    EXPECT_EQ(a.segments[i].weight, b.segments[i].weight) << i;
  }
  ASSERT_EQ(a.rings.size(), b.rings.size());
  for (size_t i = 0; i < a.rings.size(); ++i) {
    EXPECT_EQ(a.rings[i].centre, b.rings[i].centre);
    EXPECT_EQ(a.rings[i].normal, b.rings[i].normal);
    EXPECT_EQ(a.rings[i].radius, b.rings[i].radius);
    EXPECT_EQ(a.rings[i].weight, b.rings[i].weight);
  }
  ASSERT_EQ(a.dipoles.size(), b.dipoles.size());
  for (size_t i = 0; i < a.dipoles.size(); ++i) {
    EXPECT_EQ(a.dipoles[i].position, b.dipoles[i].position);
    EXPECT_EQ(a.dipoles[i].moment, b.dipoles[i].moment);
  }
}

TEST(CoilJson, RoundTripIsBitExact) {
  Coil c = sample_coil();
  std::string path = test::temp_dir() + "/roundtrip.json";
  write_coil_json(path, c);
  expect_same(c, load_coil(path));
  // Chains are written as polylines: one open, one closed, one lone segment.
  std::string text = coil_json_text(c);
  EXPECT_NE(text.find("\"closed\": false"), std::string::npos);
  EXPECT_NE(text.find("\"closed\": true"), std::string::npos);
  EXPECT_NE(text.find("\"type\": \"segment\""), std::string::npos);
}

TEST(CoilJson, PolylineExpandsToSegmentsAndDefaults) {
  std::string path = write_temp("poly.json", R"({"format": "corticomap-coil", "version": 1, "elements": [
    {"type": "polyline", "points": [[0,0,0],[1,0,0],[1,2,0]], "closed": true},
    {"type": "ring", "centre": [0,0,-1], "normal": [0,0,2], "radius": 3}]})");
  Coil c = read_coil_json(path);
  EXPECT_EQ(c.name, "poly");  // the file stem
  ASSERT_EQ(c.segments.size(), 3u);
  EXPECT_EQ(c.segments[2].a, Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(c.segments[2].b, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(c.segments[0].weight, 1.0);
  ASSERT_EQ(c.rings.size(), 1u);
  EXPECT_EQ(c.rings[0].normal, Eigen::Vector3d(0, 0, 1));  // normalised
  EXPECT_FALSE(c.didt_max.has_value());
}

TEST(CoilJson, MalformedFilesNameTheElementAndKey) {
  const std::string head = R"({"format": "corticomap-coil", "version": 1, "elements": [)";
  auto err = [&](const std::string& name, const std::string& elements, std::initializer_list<const char*> parts) {
    std::string path = write_temp(name, head + elements + "]}");
    expect_input_error([&] { read_coil_json(path); }, parts);
  };
  err("e1.json", R"({"type": "ring", "centre": [0,0,0], "normal": [0,0,1], "radius": 1},
                    {"type": "ring", "centre": [0,0], "normal": [0,0,1], "radius": 1})",
      {"e1.json", "element 1 (ring)", "'centre'", "[x, y, z]"});
  err("e2.json", R"({"type": "polyline", "points": [[0,0,0]]})", {"element 0 (polyline)", "'points'", "at least 2"});
  err("e3.json", R"({"type": "segment", "a": [0,0,0], "b": [1,"x",0]})", {"element 0 (segment)", "'b'", "number"});
  err("e4.json", R"({"type": "coil"})", {"element 0", "unknown element type"});
  err("e5.json", R"({"type": "ring", "centre": [0,0,0], "normal": [0,0,1], "radius": -1})", {"'radius'", "positive"});
  err("e6.json", R"({"type": "dipole", "position": [0,0,0], "moment": [0,0,1], "wieght": 2})",
      {"unknown key 'wieght'"});
  err("e7.json", R"({"type": "ring", "centre": [0,0,0], "normal": [0,0,0], "radius": 1})", {"'normal'", "non-zero"});
  std::string bad = write_temp("syntax.json", "{\n\"format\": \"corticomap-coil\",\n\"version\": 1,,\n}");
  expect_input_error([&] { read_coil_json(bad); }, {"syntax.json:3:", "not valid JSON"});
  std::string wrong = write_temp("wrong.json", R"({"format": "other", "version": 1, "elements": []})");
  expect_input_error([&] { read_coil_json(wrong); }, {"'format'", "corticomap-coil"});
  std::string v2 = write_temp("v2.json", R"({"format": "corticomap-coil", "version": 2, "elements": []})");
  expect_input_error([&] { read_coil_json(v2); }, {"'version'", "expected 1"});
}

TEST(LoadCoil, UnknownExtensionIsAnInputError) {
  std::string path = write_temp("coil.stl", "solid");
  expect_input_error([&] { load_coil(path); }, {"coil.stl", "'.stl'", ".json", ".ccd", ".tcd"});
  expect_input_error([&] { load_coil(test::temp_dir() + "/missing.json"); }, {"missing.json", "cannot open"});
  expect_input_error([&] { save_coil(test::temp_dir() + "/x.tcd", sample_coil()); }, {"x.tcd", "cannot write"});
}

}  // namespace
}  // namespace cm::coil
