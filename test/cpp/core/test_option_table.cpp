// The option tables (core/option_table.h): each kind of entry reads and writes the members it names,
// the CLI spelling follows the name unless .cli() gives one, and nested structs are visited in order.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/option_table.h"

namespace demo {

enum class Mode { fast, exact };
inline Mode parse_mode(const std::string& s) { return s == "exact" ? Mode::exact : Mode::fast; }
inline const char* mode_name(Mode m) { return m == Mode::exact ? "exact" : "fast"; }

struct Inner {
  double radius_mm = 2;
};
inline auto options(const Inner*) {
  return cm::option_table<Inner>("Inner", cm::option("radius", &Inner::radius_mm, "mm"));
}

struct Outer {
  double step_mm = 1, step_deg = 3;
  int count = 4;
  Mode mode = Mode::fast;
  double fraction = 0.25;
  bool check = true;
  int twice = 5;
  Inner inner;
};
inline auto options(const Outer*) {
  using O = Outer;
  return cm::option_table<O>(
      "Outer", cm::option("max_step", "mm,deg", &O::step_mm, &O::step_deg), cm::option("count", &O::count, "n"),
      cm::choice("mode", &O::mode, parse_mode, mode_name, "fast or exact"),
      cm::scaled("percent", &O::fraction, 100.0, "%"), cm::option("check", &O::check, "check").cli("no-check"),
      cm::custom<O, int>(
          "twice", [](const O& o) { return 2 * o.twice; }, [](O& o, const int& v) { o.twice = v / 2; }, "2 x twice"),
      cm::nest(&O::inner));
}

}  // namespace demo

namespace {

TEST(OptionTable, EveryKindReadsAndWritesItsMembers) {
  demo::Outer o;
  std::vector<std::string> names, cli;
  cm::for_each_entry<demo::Outer>([&](const auto& e) {
    if constexpr (!cm::is_nest<std::decay_t<decltype(e)>>::value)
      names.push_back(e.name), cli.push_back(e.cli_spelling());
  });
  EXPECT_EQ(names, (std::vector<std::string>{"max_step", "count", "mode", "percent", "check", "twice"}));
  EXPECT_EQ(cli, (std::vector<std::string>{"max-step", "count", "mode", "percent", "no-check", "twice"}));
  const auto entries = cm::option_table_of<demo::Outer>().entries;
  EXPECT_EQ(std::get<0>(entries).access.get(o), std::make_tuple(1.0, 3.0));
  std::get<0>(entries).access.set(o, {7.0, 8.0});
  EXPECT_EQ(o.step_mm, 7.0);
  EXPECT_EQ(o.step_deg, 8.0);
  EXPECT_EQ(std::get<2>(entries).access.get(o), "fast");
  std::get<2>(entries).access.set(o, "exact");
  EXPECT_EQ(o.mode, demo::Mode::exact);
  EXPECT_DOUBLE_EQ(std::get<3>(entries).access.get(o), 25.0);
  std::get<3>(entries).access.set(o, 50.0);
  EXPECT_DOUBLE_EQ(o.fraction, 0.5);
  EXPECT_EQ(std::get<5>(entries).access.get(o), 10);
  std::get<5>(entries).access.set(o, 6);
  EXPECT_EQ(o.twice, 3);
}

TEST(OptionTable, NestedStructsAreVisitedAndAnyEntryStopsAtTheFirstMatch) {
  demo::Outer o;
  int visited = 0;
  const bool found = cm::any_entry<demo::Outer>([&](const auto& e) {
    ++visited;
    if constexpr (cm::is_nest<std::decay_t<decltype(e)>>::value) {
      cm::for_each_entry<demo::Inner>([&](const auto& inner) { inner.access.set(o.*e.member, 9.0); });
      return true;
    } else {
      return false;
    }
  });
  EXPECT_TRUE(found);
  EXPECT_EQ(visited, 7);
  EXPECT_EQ(o.inner.radius_mm, 9.0);
  EXPECT_FALSE(cm::any_entry<demo::Inner>([](const auto& e) { return std::string(e.name) == "none"; }));
}

}  // namespace
