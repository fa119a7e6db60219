#pragma once
// The one mechanism behind the library's parse_*/ *_name pairs for option strings: a table of
// (value, name) pairs per enum; parsing an unknown name throws InputError listing the choices.
#include <string>
#include <utility>
#include <vector>

#include "core/input_error.h"

namespace cm {

template <class E>
using EnumNames = std::vector<std::pair<E, const char*>>;

template <class E>
E parse_enum(const EnumNames<E>& names, const std::string& text, const char* what) {
  std::string choices;
  for (const auto& [value, name] : names) {
    if (text == name) return value;
    choices += (choices.empty() ? "" : ", ") + std::string(name);
  }
  throw InputError("unknown " + std::string(what) + " '" + text + "' (expected " + choices + ")");
}

template <class E>
const char* enum_name(const EnumNames<E>& names, E value) {
  for (const auto& [v, name] : names)
    if (v == value) return name;
  return "?";
}

}  // namespace cm
