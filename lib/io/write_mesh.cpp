#include "io/write_mesh.h"

#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>

#include <algorithm>
#include <cctype>

#include "core/input_error.h"
#include "core/output_files.h"
#include "io/per_vertex_normals.h"
#include "io/vtk_polydata.h"
#include "io/vtp_file.h"

namespace cm::io {
namespace {

template <class Writer>
void write_with_vtk(const std::string& path, const TriangleMesh& mesh, const std::string& format) {
  vtkSmartPointer<vtkPolyData> polydata = polydata_from_mesh(mesh);
  write_output(path, [&](const std::string& tmp) {
    vtkNew<Writer> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(polydata);
    if constexpr (!std::is_same_v<Writer, vtkOBJWriter>) writer->SetFileTypeToBinary();
    VtkErrors errors(writer);
    const int ok = writer->Write();
    errors.throw_if_failed(path, "cannot write " + format + " file (is the folder writable?)");
    if (!ok) throw_input_error(path, 0, "cannot write " + format + " file (is the folder writable?)");
  });
}

}  // namespace

std::string mesh_output_format(const std::string& path, const std::string& option) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const size_t slash = lower.find_last_of('/'), dot = lower.find_last_of('.');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : lower.substr(dot);
  for (const char* known : {".vtp", ".vtk", ".stl", ".ply", ".obj"})
    if (ext == known) return ext;
  throw_input_error(
      path, 0, option + ": cannot write meshes with extension '" + ext + "' (expected .vtp, .vtk, .stl, .ply or .obj)");
}

void write_mesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = mesh_output_format(path);
  if (ext == ".vtp") return write_vtp(path, mesh);
  validate_mesh(mesh, path);
  TriangleMesh m = mesh;
  if (m.normals.rows() != m.vertices.rows()) m.normals = per_vertex_normals(m.vertices, m.faces);
  if (ext == ".vtk") return write_with_vtk<vtkPolyDataWriter>(path, m, "legacy VTK");
  m.normals.resize(0, 3);  // STL has face normals of its own; PLY and OBJ get positions and faces
  if (ext == ".stl") return write_with_vtk<vtkSTLWriter>(path, m, "STL");
  if (ext == ".ply") return write_with_vtk<vtkPLYWriter>(path, m, "PLY");
  return write_with_vtk<vtkOBJWriter>(path, m, "OBJ");
}

}  // namespace cm::io
