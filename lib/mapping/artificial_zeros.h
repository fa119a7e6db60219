#pragma once
// Artificial zero measurements ([Matthaeus2008] §4.5.3.1-2): extra stimulation sites far from the stimulated
// region whose response is "nothing": 0 for amplitude data (MEP, mV), the no-response code for
// threshold data ([Matthaeus2008]: 111 % of the stimulator output). They add data pairs with a low field at
// the representation site and a null response, which [Matthaeus2008] found to steady the statistics of
// small sessions (34 + 17 and 12 + 19 sites).
//
// Placement ([Matthaeus2008] only says "a ring ... in big distance to the hotspot"): the head is
// approximated by a sphere whose centre c is the least-squares intersection of the coil z axes
// (they point into the head) and whose radius r is the mean distance from c to the coil centres.
// The N sites lie on that sphere on a ring at geodesic distance `radius_mm` from the mean coil
// centre, equally spaced in azimuth; each coil's +z points at c and its +y is the mean +y of the
// session projected onto the tangent plane (so the handle keeps the session's direction). When the
// coil axes are too close to parallel to intersect (condition of the 3x3 system < 1e-6), c is the
// mean coil centre moved 80 mm along the mean +z. The added pulses have didt = the session's
// median didt.
#include <Eigen/Dense>
#include <vector>

#include "core/describe.h"
#include "mapping/stimulation_records.h"
#include "stats/statistic.h"

namespace cm::mapping {

struct ArtificialZeroOptions {
  int count = 0;            // N sites; 0 adds nothing
  double radius_mm = 60.0;  // geodesic distance of the ring from the stimulated region's centre
  stats::ResponseKind kind = stats::ResponseKind::Amplitude;
  double no_response_value = 111.0;  // the response of every artificial site for threshold data
};

struct ArtificialZeros {
  std::vector<Eigen::Matrix4d> poses;
  double value = 0;
  double radius_mm = 0;
  Eigen::Vector3d sphere_centre = Eigen::Vector3d::Zero();
  double sphere_radius = 0;
};
CM_DESCRIBE(ArtificialZeros, "[Matthaeus2008] §4.5.3.1-2: the sites added far from the stimulated region",
            (poses, "(n, 4, 4) ^M T_C of the added sites"), (value, "their response (every muscle)"),
            (radius_mm, "the ring's geodesic distance (the option)"), (sphere_centre, "mm"), (sphere_radius, "mm"))

// The sites for a session (records only supplies poses and didt). Throws InputError for count < 0,
// radius_mm <= 0, or a ring that would wrap past the far pole (radius_mm >= pi r).
ArtificialZeros artificial_zeros(const StimulationRecords& records, const ArtificialZeroOptions& options);

// records with the sites appended (responses `value` for every muscle, lines 0).
StimulationRecords with_artificial_zeros(const StimulationRecords& records, const ArtificialZeros& zeros);

}  // namespace cm::mapping
