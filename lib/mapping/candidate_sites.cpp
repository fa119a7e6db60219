#include "mapping/candidate_sites.h"

#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/json_file.h"
#include "core/validate.h"

namespace cm::mapping {
namespace {

Eigen::Matrix4d pose_from_json(const nlohmann::json& j, const std::string& file, const std::string& what) {
  Eigen::Matrix4d T;
  if (!j.is_array() || j.size() != 4) throw_input_error(file, 0, what + ": expected a pose of 4 rows of 4 numbers");
  for (int r = 0; r < 4; ++r) {
    const auto& row = j[size_t(r)];
    if (!row.is_array() || row.size() != 4)
      throw_input_error(file, 0, what + ": expected a pose of 4 rows of 4 numbers (row " + std::to_string(r + 1) + ")");
    for (int c = 0; c < 4; ++c) {
      if (!row[size_t(c)].is_number())
        throw_input_error(file, 0,
                          what + ": row " + std::to_string(r + 1) + " holds a non-number (null is how JSON writes " +
                              "a non-finite value)");
      T(r, c) = row[size_t(c)].get<double>();
    }
  }
  return T;
}

void check_pose(const Eigen::Matrix4d& T, const std::string& file, const std::string& what) {
  try {
    require_rigid(T, what);
  } catch (const InputError& e) {
    if (file.empty()) throw;
    throw_input_error(file, 0, e.what());
  }
}

}  // namespace

CandidateSites read_candidate_sites(const std::vector<std::string>& paths) {
  if (paths.empty()) throw InputError("--candidates: give at least one `plan grid` JSON file");
  CandidateSites c;
  for (const auto& path : paths) {
    const nlohmann::json j = read_json_file(path);
    if (!j.is_object() || !j.contains("targets") || !j["targets"].is_array())
      throw_input_error(path, 0, "expected a `corticomap plan grid` output: an object with a \"targets\" list");
    const auto& targets = j["targets"];
    if (targets.empty()) throw_input_error(path, 0, "no candidate poses: the \"targets\" list is empty");
    for (size_t k = 0; k < targets.size(); ++k) {
      const std::string what = "targets[" + std::to_string(k) + "].pose";
      if (!targets[k].is_object() || !targets[k].contains("pose"))
        throw_input_error(path, 0, "targets[" + std::to_string(k) + "]: expected an object with a \"pose\"");
      const Eigen::Matrix4d T = pose_from_json(targets[k]["pose"], path, what);
      check_pose(T, path, what);
      c.poses.push_back(T);
      c.files.push_back(path);
      c.indices.push_back(int(k));
    }
  }
  return c;
}

CandidateSites make_candidate_sites(const std::vector<Eigen::Matrix4d>& poses) {
  if (poses.empty()) throw InputError("candidates: no candidate poses (expected an (n, 4, 4) array, n >= 1)");
  CandidateSites c;
  for (size_t k = 0; k < poses.size(); ++k) {
    check_pose(poses[k], "", "candidates[" + std::to_string(k) + "]");
    c.poses.push_back(poses[k]);
    c.files.emplace_back();
    c.indices.push_back(int(k));
  }
  return c;
}

}  // namespace cm::mapping
