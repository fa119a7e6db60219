#pragma once
// One bind_<module>(m) per library module, each in bind_<module>.cpp, called from module.cpp.
// Conventions: numpy float64 arrays in and out, (N, 3) for points; the GIL is released while
// computing; cm::InputError becomes ValueError.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/triangle_mesh.h"

namespace cm::py_bindings {
namespace py = pybind11;

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
// Faces arrive as any numpy array and are converted by faces_from_numpy (never by a wrapping cast).
using Faces = py::array;

// Checks an (N, 3) array and returns N; throws ValueError naming the argument otherwise.
size_t check_points(const Points& a, const char* name);

// (F, 3) vertex indices of any integer dtype (or floats holding whole numbers) checked against
// [0, n_vertices) before narrowing: ValueError naming `name` otherwise.
MeshFaces faces_from_numpy(const Faces& faces, size_t n_vertices, const char* name = "faces");

// A mesh from numpy vertices (N, 3) mm and faces (F, 3), validated (cm::InputError naming `what`),
// with area-weighted vertex normals.
TriangleMesh mesh_from_numpy(const Points& vertices, const Faces& faces, const char* what = "surface");

// Poses ^A T_B as numpy (n, 4, 4) and back (poses_from_numpy also takes one (4, 4)); ValueError otherwise.
py::array_t<double> poses_to_numpy(const std::vector<Eigen::Matrix4d>& poses);
std::vector<Eigen::Matrix4d> poses_from_numpy(const Points& poses);

void bind_core(py::module_& m);
void bind_io(py::module_& m);
void bind_coil(py::module_& m);
void bind_field(py::module_& m);
void bind_calibration(py::module_& m);
void bind_robot(py::module_& m);
void bind_planning(py::module_& m);
void bind_planning_head(py::module_& m);
void bind_planning_safety(py::module_& m);
void bind_stats(py::module_& m);
void bind_regression(py::module_& m);  // after bind_stats: adds to corticomap.stats
void bind_mapping(py::module_& m);
void bind_registration(py::module_& m);
void bind_headmodel(py::module_& m);
void bind_navigator(py::module_& m);

}  // namespace cm::py_bindings
