#pragma once
// The CLI options of an option struct T from its lib table (core/option_table.h), the same names,
// help texts and defaults as Python's keywords: add_struct_options adds each option (--name with
// '-' for '_', or the table's .cli spelling) with its default from `defaults` (T{} or a verb's);
// read_struct_options reads the parsed values back into t. An option that two structs share (seed)
// is added once and read into both. Numbers, strings and enum choices are single values; tuples,
// pairs and fixed-size vectors "a,b,c" (option_numbers' messages; whole numbers >= 0 for integer members);
// names "a,b,c"; optionals have no default and are set only when given; bools are switches.
#include <Eigen/Core>
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/input_error.h"
#include "core/option_table.h"
#include "verbs.h"

namespace cm::cli {

template <class V>
struct is_tuple : std::false_type {};
template <class... M>
struct is_tuple<std::tuple<M...>> : std::true_type {};
template <class A, class B>
struct is_tuple<std::pair<A, B>> : std::true_type {};
template <class V>
struct is_optional : std::false_type {};
template <class V>
struct is_optional<std::optional<V>> : std::true_type {};
template <class V, class = void>
struct is_fixed_vector : std::false_type {};  // Eigen::Vector3d, robot::Joints
template <class V>
struct is_fixed_vector<V, std::enable_if_t<std::is_base_of_v<Eigen::MatrixBase<V>, V>>>
    : std::bool_constant<V::ColsAtCompileTime == 1 && (V::RowsAtCompileTime > 0)> {};
// Values written "a,b,c" on the command line.
template <class V>
constexpr bool is_number_list = is_tuple<V>::value || is_fixed_vector<V>::value;

template <class V, size_t... I>
std::string vector_text(const V& v, std::index_sequence<I...>) {
  return numbers_text({double(v[I])...});
}

template <class V>
struct all_integral;
template <class... M>
struct all_integral<std::tuple<M...>> : std::bool_constant<(std::is_integral_v<M> && ...)> {};
template <class A, class B>
struct all_integral<std::pair<A, B>> : std::bool_constant<std::is_integral_v<A> && std::is_integral_v<B>> {};
template <class V>
constexpr bool all_integral_v = all_integral<V>::value;

template <class V>
std::string list_text(const V& v) {
  if constexpr (is_fixed_vector<V>::value)
    return vector_text(v, std::make_index_sequence<size_t(V::RowsAtCompileTime)>{});
  else
    return std::apply([](auto... x) { return numbers_text({double(x)...}); }, v);
}

// The numbers of a list option as V; integer members must be whole numbers >= 0.
template <class V>
V list_value(const boost::program_options::variables_map& vm, const std::string& name) {
  if constexpr (is_fixed_vector<V>::value) {
    const auto v = option_numbers(vm, name, size_t(V::RowsAtCompileTime));
    return Eigen::Map<const V>(v.data());
  } else {
    constexpr size_t n = std::tuple_size_v<V>;
    const auto v = option_numbers(vm, name, n);
    V out;
    size_t i = 0;
    auto take = [&](auto& x) {
      using M = std::decay_t<decltype(x)>;
      const double d = v[i++];
      if constexpr (std::is_integral_v<M>) {
        if (d != std::floor(d) || d < 0 || d > double(std::numeric_limits<M>::max())) {
          static const char* words[] = {"", "one", "two", "three", "four", "five", "six"};
          constexpr bool whole = all_integral_v<V>;
          static_assert(!whole || n <= 6, "a count word per tuple size");
          throw InputError("--" + name + ": expected " +
                           (whole ? std::string(words[n]) + " whole numbers >= 0"
                                  : "number " + std::to_string(i) + " to be a whole number >= 0") +
                           (whole ? "" : ", got '" + vm[name].as<std::string>() + "'"));
        }
      }
      x = static_cast<M>(d);
    };
    std::apply([&](auto&... x) { (take(x), ...); }, out);
    return out;
  }
}

using Names = std::vector<std::string>;
// The value types the CLI reads; an option of any other type has .cli("") in its table.
template <class V>
constexpr bool is_names = std::is_same_v<V, Names> || std::is_same_v<V, NameList>;
template <class V>
constexpr bool plain_cli_value =
    std::is_arithmetic_v<V> || std::is_same_v<V, std::string> || is_number_list<V> || is_names<V>;
template <class V>
struct cli_value : std::bool_constant<plain_cli_value<V>> {};
template <class V>
struct cli_value<std::optional<V>> : std::bool_constant<plain_cli_value<V>> {};

// One given value: a number list, names "a,b,c" or a plain value.
template <class V>
V single_value(const boost::program_options::variables_map& vm, const std::string& name) {
  if constexpr (is_number_list<V>) {
    return list_value<V>(vm, name);
  } else if constexpr (std::is_same_v<V, NameList>) {
    return NameList(vm[name].as<std::string>());
  } else if constexpr (std::is_same_v<V, Names>) {
    Names names;
    std::stringstream in(vm[name].as<std::string>());
    for (std::string s; std::getline(in, s, ',');) names.push_back(s);
    return names;
  } else
    return vm[name].template as<V>();
}

// only: the Python names of the options to add (nested structs' included); empty: all.
template <class T>
void add_struct_options(boost::program_options::options_description& o, const T& defaults = T{},
                        const std::vector<std::string>& only = {}) {
  namespace po = boost::program_options;
  for_each_entry<T>([&](const auto& e) {
    using E = std::decay_t<decltype(e)>;
    if constexpr (is_nest<E>::value) {
      add_struct_options(o, defaults.*e.member, only);
    } else {
      using V = typename decltype(e.access)::value_type;
      const std::string name = e.cli_spelling();
      const V value = e.access.get(defaults);
      if (name.empty() || o.find_nothrow(name, false)) return;  // not on the CLI, or added by another struct
      if (!only.empty() && std::find(only.begin(), only.end(), e.name) == only.end()) return;
      if constexpr (!cli_value<V>::value)
        throw std::logic_error("--" + name + ": no CLI form for this option's type (give it .cli(\"\"))");
      else if constexpr (std::is_same_v<V, bool>)
        o.add_options()(name.c_str(), name.rfind("no-", 0) == 0 ? ("do not " + std::string(e.help)).c_str() : e.help);
      else if constexpr (is_optional<V>::value)
        o.add_options()(
            name.c_str(),
            po::value<
                std::conditional_t<is_number_list<typename V::value_type>, std::string, typename V::value_type>>(),
            e.help);
      else if constexpr (is_number_list<V>)
        o.add_options()(name.c_str(), po::value<std::string>()->default_value(list_text(value)), e.help);
      else if constexpr (is_names<V>) {
        Names names;
        if constexpr (std::is_same_v<V, NameList>)
          names = names_of(value);
        else
          names = value;
        o.add_options()(name.c_str(),
                        po::value<std::string>()->default_value(std::accumulate(
                            names.begin(), names.end(), std::string(),
                            [](const std::string& a, const std::string& b) { return a.empty() ? b : a + "," + b; })),
                        e.help);
      } else
        o.add_options()(name.c_str(), po::value<V>()->default_value(value), e.help);
    }
  });
}

template <class T>
void read_struct_options(const boost::program_options::variables_map& vm, T& t,
                         const std::vector<std::string>& only = {}) {
  for_each_entry<T>([&](const auto& e) {
    using E = std::decay_t<decltype(e)>;
    if constexpr (is_nest<E>::value) {
      read_struct_options(vm, t.*e.member, only);
    } else {
      using V = typename decltype(e.access)::value_type;
      const std::string name = e.cli_spelling();
      if (name.empty() || !vm.count(name)) return;
      if (!only.empty() && std::find(only.begin(), only.end(), e.name) == only.end()) return;
      if constexpr (!cli_value<V>::value)
        return;  // refused by add_struct_options
      else if constexpr (std::is_same_v<V, bool>)
        e.access.set(t, name.rfind("no-", 0) != 0);
      else if constexpr (is_optional<V>::value)
        e.access.set(t, single_value<typename V::value_type>(vm, name));
      else
        e.access.set(t, single_value<V>(vm, name));
    }
  });
}

}  // namespace cm::cli
