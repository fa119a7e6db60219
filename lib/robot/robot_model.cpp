#include "robot/robot_model.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/data_dir.h"
#include "core/input_error.h"
#include "core/json_file.h"

namespace cm::robot {

namespace {
constexpr double kDeg = M_PI / 180.0;

[[noreturn]] void fail(const std::string& path, const std::string& message) { throw_input_error(path, 0, message); }

double number_field(const nlohmann::json& obj, const char* key, const std::string& path, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key)) fail(path, where + ": missing number '" + key + "'");
  const auto& v = obj.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(path, where + ": '" + key + "' must be a finite number");
  return v.get<double>();
}

// The text of `key`, or `fallback` when the key is absent.
std::string text_field(const nlohmann::json& obj, const char* key, const std::string& fallback,
                       const std::string& path) {
  if (!obj.contains(key)) return fallback;
  const auto& v = obj.at(key);
  if (!v.is_string()) fail(path, std::string("'") + key + "' must be a string, got " + v.type_name());
  return v.get<std::string>();
}

std::array<double, 6> six_numbers(const nlohmann::json& obj, const char* key, const std::string& path) {
  if (!obj.contains(key)) fail(path, std::string("missing array '") + key + "' of 6 numbers");
  const auto& v = obj.at(key);
  if (!v.is_array() || v.size() != 6) fail(path, std::string("'") + key + "' must be an array of 6 numbers");
  std::array<double, 6> out{};
  for (size_t i = 0; i < 6; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      fail(path, std::string("'") + key + "'[" + std::to_string(i) + "] must be a finite number");
    out[i] = v[i].get<double>();
  }
  return out;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open robot definition");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

Robot parse_robot_json(const std::string& text, const std::string& path) {
  const nlohmann::json j = parse_json(text, path);
  if (!j.is_object()) fail(path, "robot definition must be a JSON object");
  Robot r;
  r.name = text_field(j, "name", std::filesystem::path(path).stem().string(), path);
  r.source = text_field(j, "source", "", path);
  if (!j.contains("opw")) fail(path, "missing object 'opw' with a1, a2, b, c1, c2, c3, c4 (mm)");
  const auto& o = j.at("opw");
  r.opw.a1 = number_field(o, "a1", path, "opw");
  r.opw.a2 = number_field(o, "a2", path, "opw");
  r.opw.b = number_field(o, "b", path, "opw");
  r.opw.c1 = number_field(o, "c1", path, "opw");
  r.opw.c2 = number_field(o, "c2", path, "opw");
  r.opw.c3 = number_field(o, "c3", path, "opw");
  r.opw.c4 = number_field(o, "c4", path, "opw");
  if (r.opw.c2 <= 0 || std::hypot(r.opw.a2, r.opw.c3) <= 0)
    fail(path, "opw: c2 and sqrt(a2^2 + c3^2) must be positive");
  r.opw.offsets_deg = j.contains("offsets_deg") ? six_numbers(j, "offsets_deg", path) : std::array<double, 6>{};
  if (j.contains("signs")) {
    auto s = six_numbers(j, "signs", path);
    for (int i = 0; i < 6; ++i) {
      if (s[i] != 1 && s[i] != -1) fail(path, "'signs'[" + std::to_string(i) + "] must be 1 or -1");
      r.opw.signs[i] = static_cast<int>(s[i]);
    }
  }
  auto lo = six_numbers(j, "joint_lower_deg", path), hi = six_numbers(j, "joint_upper_deg", path);
  for (int i = 0; i < 6; ++i) {
    if (!(lo[i] < hi[i]))
      fail(path, "joint " + std::to_string(i + 1) + ": joint_lower_deg must be below joint_upper_deg");
    r.lower_deg[i] = lo[i];
    r.upper_deg[i] = hi[i];
  }
  if (j.contains("link_radii_mm")) {
    const auto& v = j.at("link_radii_mm");
    if (!v.is_array() || v.size() != 5) fail(path, "'link_radii_mm' must be an array of 5 numbers (mm)");
    for (size_t i = 0; i < 5; ++i) {
      if (!v[i].is_number() || !(v[i].get<double>() >= 0) || !std::isfinite(v[i].get<double>()))
        fail(path, "'link_radii_mm'[" + std::to_string(i) + "] must be a finite number >= 0");
      r.link_radii_mm.push_back(v[i].get<double>());
    }
  }
  for (auto [key, out] : {std::pair{"max_joint_speed_deg_s", &r.max_speed_deg_s},
                          std::pair{"max_joint_acceleration_deg_s2", &r.max_acceleration_deg_s2}}) {
    if (!j.contains(key)) continue;
    const auto v = six_numbers(j, key, path);
    for (int i = 0; i < 6; ++i) {
      if (!(v[i] > 0)) fail(path, std::string("'") + key + "'[" + std::to_string(i) + "] must be > 0");
      (*out)[i] = v[i];
    }
  }
  return r;
}

std::string robots_directory() { return data_path("robots"); }

std::vector<std::string> shipped_robot_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(robots_directory(), ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Robot Robot::load(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  std::string path = name_or_path;
  const bool looks_like_path =
      name_or_path.find('/') != std::string::npos || fs::path(name_or_path).extension() == ".json";
  if (!looks_like_path) {
    path = robots_directory() + "/" + name_or_path + ".json";
    if (!fs::exists(path)) {
      std::string list;
      for (const auto& n : shipped_robot_names()) list += (list.empty() ? "" : ", ") + n;
      throw InputError("unknown robot '" + name_or_path + "': expected a JSON file or one of: " +
                       (list.empty() ? "(none found in " + robots_directory() + ")" : list));
    }
  }
  return parse_robot_json(read_text(path), path);
}

bool within_limits(const Robot& robot, const Joints& q, double tol) {
  for (int i = 0; i < 6; ++i)
    if (!(q[i] >= robot.lower_deg[i] - tol && q[i] <= robot.upper_deg[i] + tol)) return false;
  return true;
}

Eigen::Matrix<double, 6, 1> model_angles(const OpwParameters& p, const Joints& q) {
  Eigen::Matrix<double, 6, 1> t;
  for (int i = 0; i < 6; ++i) t[i] = (q[i] * p.signs[i] - p.offsets_deg[i]) * kDeg;
  return t;
}

Joints controller_joints(const OpwParameters& p, const Eigen::Matrix<double, 6, 1>& theta) {
  Joints q;
  for (int i = 0; i < 6; ++i) q[i] = (theta[i] / kDeg + p.offsets_deg[i]) * p.signs[i];
  return q;
}

}  // namespace cm::robot
