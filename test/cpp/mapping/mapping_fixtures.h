#pragma once
// Small synthetic anatomy for mapping tests: a spherical "cortex" cap of radius 70 mm inside a
// spherical "scalp" of radius 85 mm, a ring coil, and sessions simulated on them.
#include <cmath>
#include <map>
#include <utility>

#include "coil/coil.h"
#include "core/triangle_mesh.h"
#include "io/per_vertex_normals.h"
#include "support/meshes.h"

namespace test_mapping {

// Icosphere of the given radius, `levels` subdivisions, outward faces, with vertex normals.
inline cm::TriangleMesh icosphere(double radius, int levels) {
  cm::TriangleMesh m = cm::test::icosphere(levels, radius, cm::test::SphereProjection::each_level);
  m.normals = cm::io::per_vertex_normals(m.vertices, m.faces);
  return m;
}

// Concentric rings of a small figure-of-eight (wings at x = +-25 mm, opposite sense).
inline cm::coil::Coil figure8_rings() {
  cm::coil::Coil c;
  for (int wing = 0; wing < 2; ++wing)
    for (int t = 0; t < 6; ++t)
      c.rings.push_back({{wing ? 25.0 : -25.0, 0, 0}, {0, 0, 1}, 8.0 + 3.0 * t, wing ? 1.0 : -1.0});
  return c;
}

}  // namespace test_mapping
