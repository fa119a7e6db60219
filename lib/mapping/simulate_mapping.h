#pragma once
// Synthetic mapping sessions for checking localisation and planning protocols
// (corticomap simulate mapping). A planted hotspot vertex h on the cortex; n coil sites on the
// scalp around h's projection (uniform in a disc of radius `spread` in the tangent plane at the
// projection, each projected back onto the scalp); the coil tangential there (+z along the inward
// scalp normal), its handle 45 degrees to the midline pointing backwards and laterally (the usual
// motor-mapping orientation: yaw gamma = +45 deg on the left, -45 on the right hemisphere, the pose
// from planning::tangential_pose, the planner's convention), with a uniform yaw jitter. The response of pulse i is a
// sigmoid of the field quantity at h,
//   y_i = mep_max / (1 + exp(-(x_i(h) - x50) / slope)) * exp(noise * N(0, 1)),
// with x50 the median of x_i(h) and slope a quarter of its interquartile range, so responses span
// the sigmoid; multiplicative log-normal noise. Deterministic for a given seed.
#include <cstdint>
#include <string>

#include "coil/coil.h"
#include "core/triangle_mesh.h"
#include "mapping/field_matrix.h"
#include "mapping/stimulation_records.h"

namespace cm::mapping {

struct MappingSimulation {
  int hotspot_vertex = 0;
  int n_pulses = 40;
  std::uint64_t seed = 1;
  double noise = 0.2;          // sigma of the log-normal response noise
  double spread = 20.0;        // mm, radius of the stimulation area on the scalp
  double yaw_jitter = 10.0;    // degrees, uniform in [-j, j]
  double handle_angle = 45.0;  // degrees between handle and the posterior midline direction
  double mep_max = 2.0;        // mV
  double didt = 1e6;           // A/s for every pulse
  std::string muscle = "APB";
  FieldQuantity quantity = FieldQuantity::Magnitude;
};

// Anterior is +y and left is -x (RAS, as FreeSurfer and MNI coordinates).
StimulationRecords simulate_mapping(const TriangleMesh& cortex, const TriangleMesh& scalp, const coil::Coil& coil,
                                    const MappingSimulation& sim);

// The cortex vertex nearest to a point (mm).
int nearest_vertex(const TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace cm::mapping
