#pragma once
// Candidate coil poses for the adaptive next site (mapping/next_site.h): `corticomap plan grid` outputs or
// arrays of poses ^M T_C (mm), each checked finite and rigid (core/validate.h).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace cm::mapping {

// Candidate coil poses ^M T_C, each with where it came from (for messages and the output).
struct CandidateSites {
  std::vector<Eigen::Matrix4d> poses;
  std::vector<std::string> files;  // the file of each ("" from arrays)
  std::vector<int> indices;        // its index in the file's "targets" (or in the array)
};

// `plan grid` outputs ({"targets": [{"pose": 4 rows of 4, ...}, ...]}), concatenated in order (one file per
// yaw gives several yaws). Throws InputError naming the file and target: no targets, a pose that is not
// 4 x 4 numbers, non-finite or not rigid.
CandidateSites read_candidate_sites(const std::vector<std::string>& paths);
// From arrays (Python): the same checks, "candidates[k]" in messages.
CandidateSites make_candidate_sites(const std::vector<Eigen::Matrix4d>& poses);

}  // namespace cm::mapping
