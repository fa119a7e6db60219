#pragma once
// JSON (nlohmann) for Eigen matrices, the one serialisation of poses, points and vectors in every
// result's to_json: a vector type (one row or one column at compile time) is a flat list, any other matrix a list of
// rows (so a 4x4 pose is 4 rows of 4 numbers, row-major, as in pose files). Non-finite values
// become null (nlohmann's rule for NaN and infinity).
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace nlohmann {

template <class S, int R, int C, int O, int MR, int MC>
struct adl_serializer<Eigen::Matrix<S, R, C, O, MR, MC>> {
  static void to_json(json& j, const Eigen::Matrix<S, R, C, O, MR, MC>& m) {
    j = json::array();
    if constexpr (R == 1 || C == 1) {  // by type: a PointMatrix of one row stays a list of rows
      for (Eigen::Index i = 0; i < m.size(); ++i) j.push_back(m.data()[i]);
      return;
    }
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      json row = json::array();
      for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
      j.push_back(row);
    }
  }
};

}  // namespace nlohmann
