// core/json_file.h: syntax errors and duplicated keys are InputErrors naming the file and line.
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/json_file.h"

namespace cm {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_json(text, "c.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFile, ValidJsonParses) {
  const auto j = parse_json("{\"a\": 1, \"b\": {\"a\": 2}, \"c\": [{\"a\": 3}, {\"a\": 4}]}", "c.json");
  EXPECT_EQ(j["b"]["a"], 2);
  EXPECT_EQ(j["c"][1]["a"], 4);  // the same key in sibling objects is fine
}

TEST(JsonFile, DuplicatedKeysAreAnErrorNamingKeyAndLine) {
  const std::string m = error_of("{\n  \"name\": \"x\",\n  \"elements\": [],\n  \"name\": \"y\"\n}\n");
  EXPECT_NE(m.find("c.json:4"), std::string::npos) << m;
  EXPECT_NE(m.find("\"name\""), std::string::npos) << m;
  EXPECT_NE(error_of("{\"o\": {\"k\": 1,\n \"k\": 2}}").find("c.json:2: key \"k\""), std::string::npos);
}

TEST(JsonFile, SyntaxErrorsNameTheLine) {
  EXPECT_NE(error_of("{\n\"a\": 1,\n}").find("c.json:3: not valid JSON"), std::string::npos)
      << error_of("{\n\"a\": 1,\n}");
  EXPECT_NE(error_of("").find("c.json"), std::string::npos);
}

}  // namespace
}  // namespace cm
