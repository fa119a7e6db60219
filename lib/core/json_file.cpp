#include "core/json_file.h"

#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <vector>

#include "core/input_error.h"

namespace cm {
namespace {

// Reads text and remembers how far nlohmann's lexer got, so a key event can be given its line.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* p;
  const char** furthest;
  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    ++p;
    if (p > *furthest) *furthest = p;
    return *this;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
  bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

long line_at(const std::string& text, size_t offset) {
  long line = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& path) {
  const char* furthest = text.data();
  std::vector<std::set<std::string>> keys;  // one set per open object
  std::string duplicate;
  size_t duplicate_at = 0;
  nlohmann::json::parser_callback_t cb = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start)
      keys.emplace_back();
    else if (event == E::object_end && !keys.empty())
      keys.pop_back();
    else if (event == E::key && !keys.empty() && duplicate.empty() &&
             !keys.back().insert(parsed.get<std::string>()).second) {
      duplicate = parsed.get<std::string>();
      duplicate_at = static_cast<size_t>(furthest - text.data());
    }
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(CountingIterator{text.data(), &furthest},
                              CountingIterator{text.data() + text.size(), &furthest}, cb);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const size_t at = what.find("parse error");
    throw_input_error(path, line_at(text, e.byte > 0 ? e.byte - 1 : 0),
                      "not valid JSON (" + (at == std::string::npos ? what : what.substr(at)) + ")");
  } catch (const nlohmann::json::out_of_range& e) {  // a number beyond double's range, 1e400 (found by fuzzing)
    throw_input_error(path, line_at(text, static_cast<size_t>(furthest - text.data())),
                      std::string("number out of range (") + e.what() + ")");
  }
  if (!duplicate.empty())
    throw_input_error(path, line_at(text, duplicate_at),
                      "key \"" + duplicate + "\" appears twice in one JSON object (which one is meant?)");
  return j;
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path, 0, "cannot open file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_json(ss.str(), path);
}

}  // namespace cm
