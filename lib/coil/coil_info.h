#pragma once
// A summary of a coil: element counts, filament length, bounding box, dI/dt limit.
// Lengths mm; wire_length sums |b - a| over segments and 2*pi*r over rings (geometric length of
// the filaments); ampere_turn_length weights each by |weight| (turns), which is the wire length
// of the real winding when a filament stands for several turns. Dipoles have no length.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "coil/coil.h"

namespace cm::coil {

struct CoilInfo {
  std::string name, source;
  size_t segments = 0, rings = 0, dipoles = 0;
  double wire_length = 0.0;         // mm
  double ampere_turn_length = 0.0;  // mm (sum of |weight| * length)
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero(),
                  bbox_max = Eigen::Vector3d::Zero();           // mm, exact for rings; a sampled coil: its grid
  Eigen::Vector3d dipole_moment_sum = Eigen::Vector3d::Zero();  // A*m^2 per ampere
  std::optional<double> didt_max;                               // A/s
  std::vector<std::string> notes;
};

CoilInfo coil_info(const Coil& coil);

// Human-readable, several lines.
std::string coil_info_text(const CoilInfo& info);

// The one JSON form (CLI `coil info --json`, Python CoilInfo.to_dict()): keys as in CoilInfo with
// units (wire_length_mm, ...), bbox_mm as {"min": [..], "max": [..]}, didt_max null when unknown.
void to_json(nlohmann::json& j, const CoilInfo& info);

}  // namespace cm::coil
