#pragma once
// SimNIBS .tcd coil files (JSON, SimNIBS >= 4.1). Read: "name", "brand", "stimulatorList"
// (maxdIdt in A/s), "deformList" (+ "deformRangeList"), and "coilElementList" with
//   type 1: dipoles      - "points" (mm), "values" = moments (A*m^2)
//   type 2: line elements - "points" (mm), "values" = direction x length (mm)
// Arrays are nested JSON lists or base64 of zlib-compressed little-endian float64.
// Deformations (translations "x"/"y"/"z" in mm, "rot2p" rotations in degrees about the axis
// point1 -> point2) are applied at their "initial" values, in the order an element lists them;
// Coil::notes says so. A line element (current element at p with vector v) becomes the straight
// Segment p - v/2 -> p + v/2, evaluated exactly; SimNIBS sums v / |r - p| instead (the
// difference is quantified in docs/coil-format.md). Casing models are ignored (noted).
// Type 3 (sampled-grid A field) has no currents and is rejected.
#include <optional>
#include <string>

#include "coil/coil.h"

namespace cm::coil {

struct TcdOptions {
  int stimulator = -1;  // -1: elements of all stimulators; k >= 0: only those driven by stimulator k
};
// The options selecting stimulator k (none: all), as `coil info/convert --stimulator` and Python's
// Coil.load(stimulator=) give it; throws InputError naming `what` when k < 0.
TcdOptions tcd_options(std::optional<int> stimulator, const std::string& what = "stimulator");

Coil read_tcd(const std::string& path, const TcdOptions& options = {});
Coil parse_tcd(const std::string& text, const std::string& path, const TcdOptions& options = {});

// The 4x4 transform of one "deformList" entry at value `value` (mm or degrees).
Eigen::Matrix4d tcd_deformation_matrix(const std::string& type, double value, const Eigen::Vector3d& point1,
                                       const Eigen::Vector3d& point2);

}  // namespace cm::coil
