#pragma once
// STL surfaces, ASCII and binary, read strictly (the file's triangles or an InputError, never a
// half-read mesh).
//
// Binary: an 80-byte header, a little-endian uint32 triangle count n and n records of 50 bytes
// (normal, three vertices as float32, a 2-byte attribute); the file must be exactly 84 + 50 n bytes.
// ASCII: one or more
//   solid [name]
//     facet normal ni nj nk
//       outer loop
//         vertex x y z      (three times)
//       endloop
//     endfacet              (any number of facets)
//   endsolid [name]
// keywords in any case, blank lines and optional "color ..." lines before a facet allowed; every
// vertex coordinate must parse completely as a finite float ("nan", "1.5x", 1e39 are errors naming
// the line), the normal as three numbers (it is not used: normals are recomputed from the faces).
// A file is ASCII when it starts with "solid", is not exactly the size its binary count declares,
// and "facet" or "endsolid" occurs in its first 1024 bytes (binary headers may start with "solid").
//
// Corners are merged into vertices as VTK's vtkSTLReader merges them (which read STL before, so
// results stay the same): coordinates kept as float, corners whose coordinates compare equal as
// floats (so 0 and -0 too) become one vertex, numbered in the order of first appearance; a triangle
// two of whose corners merge is dropped.
#include <string>

#include "core/triangle_mesh.h"

namespace cm::io {

// Throws InputError naming the file, and the line (ASCII) or triangle (binary), when the file is
// malformed, truncated or holds a non-finite vertex coordinate, and when it declares more than
// limits::kMaxMeshFaces triangles.
TriangleMesh read_stl_surface(const std::string& path);

}  // namespace cm::io
