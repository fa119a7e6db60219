#pragma once
// read_mesh: any supported surface file -> TriangleMesh (mm) with area-weighted vertex normals.
// Format by file name: .vtp (VTK XML polydata), .vtk (legacy VTK polydata), .stl, .ply, .obj,
// .gii / .gii.gz (GIFTI, see gifti_surface.h), .pial .white .inflated .sphere .orig .smoothwm or
// any other name whose first bytes are the FreeSurfer magic number (lh.pial, rh.white).
// gmsh .msh 2.2 (the SimNIBS head mesh; gmsh_surface.h): "FILE.msh:TAG" reads the triangles with
// physical tag TAG (a number, or wm gm csf bone skin = 1001 ... 1005), "m2m_<subject>:TAG" the
// folder's <subject>.msh; without ":TAG" the file must hold triangles of one tag only.
// Polygons and strips are triangulated. Coordinates are taken as mm, as written.
#include <string>

#include "core/triangle_mesh.h"

namespace cm::io {

struct MeshReadOptions {
  bool apply_gifti_transform = false;  // see gifti_surface.h
};

// Throws InputError naming the file and what was expected when it cannot be read, its format
// is unknown, or the mesh fails validate_mesh (no faces, NaN coordinates, bad face indices).
TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options = {});

}  // namespace cm::io
