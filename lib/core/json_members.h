#pragma once
// The JSON keys of a result that are its members' own names: CM_JSON_MEMBERS(j, r, a, b) sets
// j["a"] = r.a and j["b"] = r.b (Eigen members as core/json_eigen.h writes them), so that a to_json
// spells out only the keys that are not a member's name. j becomes an object if it is null.
#include <nlohmann/json.hpp>

#include "core/json_eigen.h"

#define CM_JSON_MEMBERS(j, r, ...)                                           \
  do {                                                                       \
    nlohmann::json& nlohmann_json_j = (j);                                   \
    const auto& nlohmann_json_t = (r);                                       \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__)) \
  } while (0)
