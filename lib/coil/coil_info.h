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
#include "core/describe.h"

namespace cm::coil {

struct CoilInfo {
  std::string name, source;
  size_t segments = 0, rings = 0, dipoles = 0;
  double wire_length = 0.0;
  double ampere_turn_length = 0.0;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero(), bbox_max = Eigen::Vector3d::Zero();
  Eigen::Vector3d dipole_moment_sum = Eigen::Vector3d::Zero();
  std::optional<double> didt_max;
  std::vector<std::string> notes;
};
CM_DESCRIBE(CoilInfo, "coil summary (CLI `coil info --json`)", (name), (source), (segments, "element count"),
            (rings, "element count"), (dipoles, "element count"),
            (wire_length_mm, &CoilInfo::wire_length, "of the filaments"),
            (ampere_turn_length_mm, &CoilInfo::ampere_turn_length, "sum of |weight| * length, mm"),
            (bbox_min, "mm, exact for rings; a sampled coil: its grid"), (bbox_max, "mm"),
            (dipole_moment_sum, "A*m^2 per ampere"), (didt_max, "A/s, None when unknown"), (notes))

CoilInfo coil_info(const Coil& coil);

// Human-readable, several lines.
std::string coil_info_text(const CoilInfo& info);

// The one JSON form (CLI `coil info --json`, Python CoilInfo.to_dict()): keys as in CoilInfo with
// units (wire_length_mm, ...), bbox_mm as {"min": [..], "max": [..]}, didt_max null when unknown.
void to_json(nlohmann::json& j, const CoilInfo& info);

}  // namespace cm::coil
