#pragma once
// Option structs described once, in lib next to each struct: `options(const T*)` (found by ADL,
// call option_table_of<T>()) returns an OptionTable naming T's Python class and listing, for each
// option, its name (the Python keyword; the CLI option is the same with '-' for '_' unless .cli()
// names another, "" for none), its help text with units, and how it maps onto T's members:
//   option("distance", &T::distance_mm, help)              one member as it is
//   option("lift", help, &T::min, &T::per_deg, &T::max)    several numbers as one tuple (CLI "a,b,c")
//   choice("objective", &T::objective, parse, name, help)  an enum through lib's parse_*/ *_name pair
//   scaled("speed", &T::fraction, 100.0, help)             factor * member (100: a fraction as %)
//   custom<T, V>("fault", get, set, help)                  anything else: V get(const T&), set(T&, V)
//   nest(&T::part)                                         the options of a member struct as T's own
// A bool option is a CLI switch: --name sets true, a .cli("no-...") name sets false (its help then
// reads "do not " + help). The CLI (apps/cli/struct_options.h) and the Python classes and keywords
// (bindings/convert.h) are built from the table; lib depends on neither boost nor pybind11.
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace cm {

// A name or several: Python a str or a list of str, the CLI one "a,b,c" string.
using NameList = std::variant<std::string, std::vector<std::string>>;
inline std::vector<std::string> names_of(const NameList& list) {
  return std::holds_alternative<std::string>(list) ? std::vector<std::string>{std::get<0>(list)} : std::get<1>(list);
}

template <class T, class M>
struct MemberAccess {
  M T::*member;
  using value_type = M;
  M get(const T& t) const { return t.*member; }
  void set(T& t, const M& v) const { t.*member = v; }
};

template <class T, class... M>
struct TupleAccess {
  std::tuple<M T::*...> members;
  using value_type = std::tuple<M...>;
  value_type get(const T& t) const {
    return std::apply([&t](auto... m) { return value_type(t.*m...); }, members);
  }
  void set(T& t, const value_type& v) const {
    std::apply([&](auto... m) { std::tie(t.*m...) = v; }, members);
  }
};

template <class T, class E, class N>
struct ChoiceAccess {
  E T::*member;
  E (*parse)(const std::string&);
  N (*to_name)(E);
  using value_type = std::string;
  std::string get(const T& t) const { return to_name(t.*member); }
  void set(T& t, const std::string& s) const { t.*member = parse(s); }
};

template <class T, class M>
struct ScaledAccess {
  M T::*member;
  M factor;
  using value_type = M;
  M get(const T& t) const { return t.*member * factor; }
  void set(T& t, const M& v) const { t.*member = v / factor; }
};

template <class T, class V>
struct CustomAccess {
  V (*getter)(const T&);
  void (*setter)(T&, const V&);
  using value_type = V;
  V get(const T& t) const { return getter(t); }
  void set(T& t, const V& v) const { setter(t, v); }
};

template <class T, class A>
struct Option {
  const char* name;
  A access;
  const char* help;
  const char* cli_name = nullptr;  // nullptr: name with '-' for '_'; "": not a CLI option
  Option cli(const char* spelling) const {
    Option o = *this;
    o.cli_name = spelling;
    return o;
  }
  std::string cli_spelling() const {
    if (cli_name) return cli_name;
    std::string s = name;
    for (char& c : s)
      if (c == '_') c = '-';
    return s;
  }
};

template <class T, class S>
struct Nest {
  S T::*member;
};
template <class E>
struct is_nest : std::false_type {};
template <class T, class S>
struct is_nest<Nest<T, S>> : std::true_type {};

template <class T, class... E>
struct OptionTable {
  const char* name;  // the Python class
  std::tuple<E...> entries;
};

template <class T, class... E>
OptionTable<T, E...> option_table(const char* name, E... entries) {
  return {name, {entries...}};
}
template <class T, class M>
Option<T, MemberAccess<T, M>> option(const char* name, M T::*member, const char* help) {
  return {name, {member}, help};
}
template <class T, class M0, class M1, class... M>
Option<T, TupleAccess<T, M0, M1, M...>> option(const char* name, const char* help, M0 T::*m0, M1 T::*m1, M T::*... m) {
  return {name, {{m0, m1, m...}}, help};
}
template <class T, class E, class N>
Option<T, ChoiceAccess<T, E, N>> choice(const char* name, E T::*member, E (*parse)(const std::string&), N (*to_name)(E),
                                        const char* help) {
  return {name, {member, parse, to_name}, help};
}
template <class T, class M>
Option<T, ScaledAccess<T, M>> scaled(const char* name, M T::*member, M factor, const char* help) {
  return {name, {member, factor}, help};
}
template <class T, class V>
Option<T, CustomAccess<T, V>> custom(const char* name, V (*get)(const T&), void (*set)(T&, const V&),
                                     const char* help) {
  return {name, {get, set}, help};
}
template <class T, class S>
Nest<T, S> nest(S T::*member) {
  return {member};
}

template <class T>
auto option_table_of() {
  return options(static_cast<const T*>(nullptr));
}
// f(entry) for each entry of T's table (options and nests) in order.
template <class T, class F>
void for_each_entry(F&& f) {
  std::apply([&f](const auto&... e) { (f(e), ...); }, option_table_of<T>().entries);
}
// Whether f(entry) is true for some entry, stopping at the first.
template <class T, class F>
bool any_entry(F&& f) {
  return std::apply([&f](const auto&... e) { return (f(e) || ...); }, option_table_of<T>().entries);
}

}  // namespace cm
