#include "io/read_mesh.h"

#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/ends_with.h"
#include "core/input_error.h"
#include "io/freesurfer_surface.h"
#include "io/gifti_surface.h"
#include "io/gmsh_surface.h"
#include "io/obj_surface.h"
#include "io/per_vertex_normals.h"
#include "io/ply_surface.h"
#include "io/stl_surface.h"
#include "io/vtk_legacy_surface.h"
#include "io/vtk_polydata.h"

namespace cm::io {
namespace {

bool has_freesurfer_extension(const std::string& lower) {
  for (const char* ext : {".pial", ".white", ".inflated", ".sphere", ".orig", ".smoothwm"})
    if (ends_with(lower, ext)) return true;
  return false;
}

template <class Reader>
TriangleMesh read_with_vtk(const std::string& path, const std::string& format) {
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  VtkErrors errors(reader);
  reader->Update();
  errors.throw_if_failed(path, "cannot read " + format + " file (expected a triangle surface)");
  return mesh_from_polydata(reader->GetOutput(), path);
}

// "FILE.msh", "FILE.msh:TAG", "m2m_<subject>" or "m2m_<subject>:TAG" -> (file, tag or ""); false
// for every other name.
bool gmsh_name(const std::string& path, std::string& file, std::string& tag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto lower_ends = [](std::string s, const std::string& suffix) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return ends_with(s, suffix);
  };
  auto m2m_file = [&](const std::string& dir) -> std::string {
    const std::string base = fs::path(dir).lexically_normal().filename().string().empty()
                                 ? fs::path(dir).lexically_normal().parent_path().filename().string()
                                 : fs::path(dir).lexically_normal().filename().string();
    if (base.compare(0, 4, "m2m_") != 0 || !fs::is_directory(dir, ec)) return "";
    return (fs::path(dir) / (base.substr(4) + ".msh")).string();
  };
  std::string candidate = path;
  tag.clear();
  if (!fs::exists(path, ec)) {
    const size_t colon = path.rfind(':');
    if (colon == std::string::npos) return false;
    candidate = path.substr(0, colon);
    tag = path.substr(colon + 1);
  }
  if (lower_ends(candidate, ".msh")) {
    file = candidate;
    return true;
  }
  const std::string m = m2m_file(candidate);
  if (!m.empty()) {
    file = m;
    return true;
  }
  return false;
}

TriangleMesh read_gmsh_name(const std::string& name, const std::string& file, const std::string& tag) {
  int t = 0;
  if (tag.empty()) {
    const std::map<int, size_t> tags = gmsh_triangle_tags(file);
    if (tags.size() != 1) {
      std::string list;
      for (const auto& [k, n] : tags)
        list += (list.empty() ? "" : ", ") + std::to_string(k) + " (" + std::to_string(n) + ")";
      throw_input_error(file, 0,
                        "holds triangles with several tags (" + (list.empty() ? std::string("none") : list) +
                            "): name the surface as '" + name +
                            ":TAG', TAG a number or wm, gm, skin (SimNIBS 1001, 1002, 1005)");
    }
    t = tags.begin()->first;
  } else {
    t = parse_gmsh_tag(tag);
  }
  return read_gmsh_surface(file, t);
}

}  // namespace

TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options) {
  std::string msh_file, msh_tag;
  if (gmsh_name(path, msh_file, msh_tag)) {
    TriangleMesh mesh = read_gmsh_name(path, msh_file, msh_tag);
    validate_mesh(mesh, msh_file);
    mesh.normals = per_vertex_normals(mesh.vertices, mesh.faces);
    return mesh;
  }
  if (!std::ifstream(path, std::ios::binary))
    throw_input_error(path, 0, "cannot open mesh file (does it exist and is it readable?)");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw_input_error(path, 0, "is a folder (expected a mesh file)");
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  TriangleMesh mesh;
  if (ends_with(lower, ".vtp"))
    mesh = read_with_vtk<vtkXMLPolyDataReader>(path, "VTK XML polydata");
  else if (ends_with(lower, ".vtk"))
    mesh = read_vtk_legacy_surface(path);
  else if (ends_with(lower, ".stl"))
    mesh = read_stl_surface(path);
  else if (ends_with(lower, ".ply"))
    mesh = read_ply_surface(path);
  else if (ends_with(lower, ".obj"))
    mesh = read_obj_surface(path);
  else if (ends_with(lower, ".gii") || ends_with(lower, ".gii.gz"))
    mesh = read_gifti_surface(path, options.apply_gifti_transform);
  else if (is_freesurfer_surface(path) || has_freesurfer_extension(lower))
    mesh = read_freesurfer_surface(path);
  else
    throw_input_error(path, 0,
                      "unknown mesh format (expected .vtp .vtk .stl .ply .obj .gii .gii.gz or a FreeSurfer "
                      "surface such as lh.pial)");
  validate_mesh(mesh, path);
  mesh.normals = per_vertex_normals(mesh.vertices, mesh.faces);
  return mesh;
}

}  // namespace cm::io
