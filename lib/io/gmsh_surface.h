#pragma once
// Triangle surfaces from gmsh .msh files (the SimNIBS head mesh, e.g. m2m_<subject>/<subject>.msh),
// format 2.2, ASCII or binary (both byte orders are detected by the binary "1" marker; only the
// machine's own is accepted). A surface is the set of triangles (element type 2) whose physical
// tag (the first element tag) equals `tag`; SimNIBS tags the tissue boundaries 1000 + tissue:
// 1001 white matter, 1002 grey matter, 1003 CSF, 1004 bone, 1005 skin. The nodes those triangles use
// are kept in file order, coordinates as written (SimNIBS: scanner RAS, mm). Other elements
// (tetrahedra, lines, points) are read past. Format 4.x is refused with a message (convert with
// `gmsh -format msh22` or meshio).
// Names: read_mesh accepts "FILE.msh:TAG" and "m2m_<subject>:TAG" (the folder's <subject>.msh), TAG a
// number or wm, gm, csf, bone, skin (see read_mesh.h).
#include <array>
#include <map>
#include <string>

#include "core/triangle_mesh.h"

namespace cm::io {

// Throws InputError naming the file and line/section for a malformed file, an unsupported version,
// or a tag with no triangles (the message lists the triangle tags present and their counts).
TriangleMesh read_gmsh_surface(const std::string& path, int tag);

// Triangle count per physical tag.
std::map<int, size_t> gmsh_triangle_tags(const std::string& path);

// "1002" or one of wm gm csf bone skin -> the SimNIBS tag; throws InputError otherwise.
int parse_gmsh_tag(const std::string& name);

}  // namespace cm::io
