#pragma once
// The JSON keys of a result that are its fields' own names. describe_json(j, r) sets j[name] for each
// field of r's description (core/describe.h): the to_json of a result whose JSON is its fields as
// they are. CM_JSON_MEMBERS(j, r, a, b) sets j["a"] = r.a and j["b"] = r.b, for a to_json that
// spells out the keys that are not fields. Eigen values as core/json_eigen.h writes them; j becomes
// an object if it is null.
#include <functional>
#include <nlohmann/json.hpp>

#include "core/describe.h"
#include "core/json_eigen.h"

namespace cm {
template <class T>
void describe_json(nlohmann::json& j, const T& r) {
  for_each_field<T>([&](const auto& f) { j[f.name] = std::invoke(f.get, r); });
}
}  // namespace cm

#define CM_JSON_MEMBERS(j, r, ...)                                           \
  do {                                                                       \
    nlohmann::json& nlohmann_json_j = (j);                                   \
    const auto& nlohmann_json_t = (r);                                       \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__)) \
  } while (0)
