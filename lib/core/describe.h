#pragma once
// One description per result struct, written once next to it: its doc text and its fields (name,
// getter, doc). Its JSON (describe_json in core/json_members.h, where the JSON is the fields as they
// are) and its Python class (bind_result in bindings/convert.h: read-only attributes, a docstring
// listing them, to_dict()) follow from it. After the struct, in its namespace:
//
//   CM_DESCRIBE(T, "what T is", (member, "doc"), (name, getter, "doc"), ...)
//
// (member, "doc") or (member) is a member under its own name; (name, getter, "doc") a field under
// another name or computed: a member pointer or a function of const T& (a getter with a comma
// outside parentheses goes in parentheses). column(...) and numbers(...) make getters over the
// records of a vector member; to_column(v) is a vector as an Eigen column (a numpy array).
#include <Eigen/Core>
#include <boost/preprocessor/cat.hpp>
#include <boost/preprocessor/punctuation/comma_if.hpp>
#include <boost/preprocessor/seq/for_each_i.hpp>
#include <boost/preprocessor/tuple/push_front.hpp>
#include <boost/preprocessor/tuple/size.hpp>
#include <boost/preprocessor/variadic/to_seq.hpp>
#include <functional>
#include <tuple>
#include <type_traits>
#include <vector>

namespace cm {

template <class G>
struct Field {
  const char* name;
  G get;  // member pointer or function of const T&
  const char* doc;
};

template <class T, class... G>
struct Description {
  const char* name;  // the C++ name as written in CM_DESCRIBE
  const char* doc;
  std::tuple<Field<G>...> fields;
};

template <class T, class... G>
Description<T, G...> description(const char* name, const char* doc, Field<G>... fields) {
  return {name, doc, {fields...}};
}
template <class G>
Field<G> make_field(const char* name, G get, const char* doc) {
  return {name, get, doc};
}

// T's description (from its CM_DESCRIBE, found by argument-dependent lookup).
template <class T>
auto description_of() {
  return describe(static_cast<const T*>(nullptr));
}
template <class T, class = void>
struct is_described : std::false_type {};
template <class T>
struct is_described<T, std::void_t<decltype(describe(static_cast<const T*>(nullptr)))>> : std::true_type {};

// f(field) for each field of T, in the order described.
template <class T, class F>
void for_each_field(F&& f) {
  std::apply([&f](const auto&... x) { (f(x), ...); }, description_of<T>().fields);
}

// [get(e) for e in records].
template <class E, class G>
auto collect(const std::vector<E>& records, G get) {
  std::vector<std::decay_t<std::invoke_result_t<G, const E&>>> out;
  out.reserve(records.size());
  for (const auto& e : records) out.push_back(std::invoke(get, e));
  return out;
}

// The getter [get(e) for e in t.part] of a vector member (or getter) part.
template <class P, class G>
auto column(P part, G get) {
  return [part, get](const auto& t) { return collect(std::invoke(part, t), get); };
}

// A vector of numbers (chars as bools) as an Eigen column: a numpy array in Python.
template <class E>
auto to_column(const std::vector<E>& v) {
  Eigen::Matrix<std::conditional_t<std::is_same_v<E, char>, bool, E>, Eigen::Dynamic, 1> out(Eigen::Index(v.size()));
  for (size_t i = 0; i < v.size(); ++i) out[Eigen::Index(i)] = v[i];
  return out;
}

// The getter to_column(get(t)).
template <class G>
auto numbers(G get) {
  return [get](const auto& t) { return to_column(std::invoke(get, t)); };
}

}  // namespace cm

#define CM_FIELD_1(T, member) ::cm::make_field(#member, &T::member, "")
#define CM_FIELD_2(T, member, doc) ::cm::make_field(#member, &T::member, doc)
#define CM_FIELD_3(T, name, get, doc) ::cm::make_field(#name, get, doc)
#define CM_FIELD_CALL_(macro, args) macro args
#define CM_FIELD_(r, T, i, e) \
  BOOST_PP_COMMA_IF(i) CM_FIELD_CALL_(BOOST_PP_CAT(CM_FIELD_, BOOST_PP_TUPLE_SIZE(e)), BOOST_PP_TUPLE_PUSH_FRONT(e, T))
#define CM_DESCRIBE(T, doc, ...)                                                                               \
  inline auto describe(const T*) {                                                                             \
    return ::cm::description<T>(#T, doc,                                                                       \
                                BOOST_PP_SEQ_FOR_EACH_I(CM_FIELD_, T, BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__))); \
  }
