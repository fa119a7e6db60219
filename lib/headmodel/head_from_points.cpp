#include "headmodel/head_from_points.h"

#include "core/input_error.h"
#include "headmodel/surface_cleanup.h"

namespace cm::headmodel {

Reconstruction parse_reconstruction(const std::string& name) {
  if (name == "afront" || name == "advancing-front") return Reconstruction::advancing_front;
  if (name == "scale-space") return Reconstruction::scale_space;
  if (name == "poisson") return Reconstruction::poisson;
  throw InputError("unknown reconstruction '" + name + "' (expected advancing-front, scale-space or poisson)");
}

const char* reconstruction_name(Reconstruction r) {
  return r == Reconstruction::advancing_front ? "advancing-front"
         : r == Reconstruction::scale_space   ? "scale-space"
                                              : "poisson";
}

TriangleMesh head_from_points(const PointsRef& points, const PointsHeadOptions& o) {
  if (points.rows() < 10)
    throw InputError("headmodel: need at least 10 digitised points, got " + std::to_string(points.rows()));
  if (!points.allFinite()) throw InputError("headmodel: a digitised point has a non-finite coordinate");
  require_decimation_fraction(o.decimate);
  TriangleMesh m;
  switch (o.method) {
    case Reconstruction::advancing_front:
      m = reconstruct_advancing_front(points, o.max_edge);
      break;
    case Reconstruction::scale_space:
      m = reconstruct_scale_space(points, o.neighbours, o.max_edge);
      break;
    case Reconstruction::poisson:
      m = reconstruct_poisson(points, o.neighbours);
      break;
  }
  if (m.faces.rows() == 0) throw InputError("headmodel: the surface reconstruction produced no triangles");
  orient_outward(m);
  sort_faces(m);  // after the orientation, which may flip every face
  return decimate_surface(smooth_surface(m, o.smooth_iterations), o.decimate);
}

}  // namespace cm::headmodel
