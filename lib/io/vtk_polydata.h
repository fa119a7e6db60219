#pragma once
// Glue between TriangleMesh and VTK: conversion both ways, and capture of the error messages VTK
// readers and writers report through events (VTK does not throw), so they become InputErrors.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

#include "core/triangle_mesh.h"

class vtkAlgorithm;
#include <vtkOutputWindow.h>

namespace cm::io {

// Triangulates polygons and strips (lines and vertices are dropped) and copies points and
// triangles; normals are left empty. Throws InputError naming `source` if nothing is left.
TriangleMesh mesh_from_polydata(vtkPolyData* polydata, const std::string& source);

// Points, triangles and (when mesh.normals has one row per vertex) point normals "Normals".
vtkSmartPointer<vtkPolyData> polydata_from_mesh(const TriangleMesh& mesh);

// While alive, catches what VTK would print (errors and warnings of every VTK object, also the
// XML parser and pipeline inside a reader) instead of letting it reach stderr. throw_if_failed()
// throws InputError(source: what (VTK: first message)) when an error, or a warning that mentions
// an error (VTK's legacy reader reports truncated data so), was reported or the
// algorithm's error code is set (algorithm may be null). Not thread-safe: VTK's output window
// is process-global.
// For programs (the CLI): VTK messages outside a VtkErrors scope become one line each on stderr,
// "corticomap: VTK warning: ..." without VTK's source location, instead of raw log output.
void route_vtk_messages();

class VtkErrors {
 public:
  explicit VtkErrors(vtkAlgorithm* algorithm);
  ~VtkErrors();
  VtkErrors(const VtkErrors&) = delete;
  VtkErrors& operator=(const VtkErrors&) = delete;
  void throw_if_failed(const std::string& source, const std::string& what) const;

 private:
  vtkAlgorithm* algorithm_;
  vtkSmartPointer<vtkOutputWindow> previous_, capture_;
  int previous_verbosity_;
};

}  // namespace cm::io
