#pragma once
// Wavefront OBJ surfaces: "v x y z [w]" vertices and "f i j k ..." faces (indices 1-based,
// negative ones relative to the vertices read so far, "i/t/n" forms take i; polygons are split
// into a fan of triangles). Texture coordinates, normals, groups and materials are ignored.
// Every vertex coordinate must parse completely as a finite number ("nan" and "1.5x" are errors,
// never 0) and every face index must name a vertex of the file.
#include <string>

#include "core/triangle_mesh.h"

namespace cm::io {

// Throws InputError naming the file and line when a vertex or face line is malformed.
TriangleMesh read_obj_surface(const std::string& path);

}  // namespace cm::io
