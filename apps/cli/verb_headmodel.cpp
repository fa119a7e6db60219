// corticomap headmodel: the virtual head outline ([Matthaeus2008] §3.3.2) from an MRI (--mri) or from
// digitised scalp points (--points), written as .vtp with outward normals. --compare-to measures
// the result against a reference surface (used for the reconstruction comparison in
// docs/registration.md) and prints JSON on stdout.
#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/validate.h"
#include "headmodel/head_from_mri.h"
#include "headmodel/head_from_points.h"
#include "headmodel/surface_cleanup.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "registration/landmark_file.h"
#include "registration/surface_closest_point.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

int run_headmodel(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("mri", po::value<std::string>(), "T1 image, NIfTI-1 (.nii or .nii.gz)")(
      "points", po::value<std::string>(), "digitised scalp points CSV x,y,z (mm)")(
      "out", po::value<std::string>()->required(), "head surface: .vtp (with normals), .vtk, .stl, .ply or .obj")(
      "threshold", po::value<std::string>()->default_value("auto"), "--mri: tissue threshold, or auto (Otsu)")(
      "smooth", po::value<int>(), "windowed-sinc smoothing iterations (default 0 for --mri, 10 for --points)")(
      "compare-to", po::value<std::string>(), "reference surface: print distances and edge counts as JSON")(
      "max-voxels", po::value<double>()->default_value(double(headmodel::MriHeadOptions{}.max_voxels)),
      "--mri: refuse images with more voxels than this (memory guard; docs/reliability.md)");
  add_struct_options<headmodel::MriHeadOptions>(opts);
  add_struct_options<headmodel::PointsHeadOptions>(opts);
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap headmodel (--mri T1.nii[.gz] | --points scalp.csv) --out head.vtp "
                    "[--threshold auto|VALUE] [--smooth N]",
                    opts, vm))
    return 0;
  if (vm.count("mri") == vm.count("points")) throw InputError("give exactly one of --mri and --points");
  io::mesh_output_format(vm["out"].as<std::string>(), "--out");
  if (vm.count("smooth") && vm["smooth"].as<int>() < 0) throw InputError("--smooth: expected >= 0 iterations");
  OutputFiles outputs(option_paths(vm, {"mri", "points", "compare-to"}), option_paths(vm, {"out"}));
  TriangleMesh mesh;
  if (vm.count("mri")) {
    headmodel::MriHeadOptions o;
    const std::string t = vm["threshold"].as<std::string>();
    if (t != "auto") {
      try {
        size_t used = 0;
        o.threshold = std::stod(t, &used);
        if (used != t.size()) throw std::invalid_argument(t);
      } catch (const std::exception&) {
        throw InputError("--threshold: expected auto or a number, got '" + t + "'");
      }
    }
    read_struct_options(vm, o);
    o.smooth_iterations = vm.count("smooth") ? vm["smooth"].as<int>() : 0;
    o.max_voxels = require_count(vm["max-voxels"].as<double>(), size_t(1) << 40, "--max-voxels", 8);
    const headmodel::MriHead h = headmodel::head_from_mri(vm["mri"].as<std::string>(), o);
    mesh = h.mesh;
    std::cerr << "corticomap headmodel: threshold " << h.threshold << (o.threshold ? "" : " (Otsu)") << ", "
              << h.regions << " connected surfaces, kept the largest; coordinates from the " << h.frame << "\n";
  } else {
    headmodel::PointsHeadOptions o;
    read_struct_options(vm, o);
    if (vm.count("smooth")) o.smooth_iterations = vm["smooth"].as<int>();
    o.decimate = vm["decimate"].as<double>();  // MriHeadOptions' --decimate, for both paths
    mesh = headmodel::head_from_points(registration::read_xyz_points(vm["points"].as<std::string>()), o);
  }
  io::write_mesh(vm["out"].as<std::string>(), mesh);
  const headmodel::EdgeCounts e = headmodel::count_edges(mesh);
  std::cerr << "corticomap headmodel: " << mesh.vertices.rows() << " vertices, " << mesh.faces.rows() << " triangles, "
            << e.boundary << " boundary edges" << (e.boundary ? "" : " (closed)") << "\n";
  if (vm.count("compare-to")) {
    // Distances at the vertices and, area-weighted, at the triangle centroids (a triangle that
    // bridges a gap between digitised areas has close vertices but a distant interior).
    const registration::SurfaceClosestPoint reference(io::read_mesh(vm["compare-to"].as<std::string>()));
    PointMatrix c, centroids(mesh.faces.rows(), 3);
    Eigen::VectorXd dist, cdist, area(mesh.faces.rows());
    for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
      const Eigen::RowVector3d a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
                               cc = mesh.vertices.row(mesh.faces(f, 2));
      centroids.row(f) = (a + b + cc) / 3;
      area(f) = 0.5 * (b - a).cross(cc - a).norm();
    }
    reference.closest(mesh.vertices, c, dist);
    reference.closest(centroids, c, cdist);
    nlohmann::json j;
    j["vertices"] = mesh.vertices.rows();
    j["triangles"] = mesh.faces.rows();
    j["boundary_edges"] = e.boundary;
    j["non_manifold_edges"] = e.non_manifold;
    j["watertight"] = e.boundary == 0 && e.non_manifold == 0;
    j["vertex_mean_distance_mm"] = dist.mean();
    j["vertex_max_distance_mm"] = dist.maxCoeff();
    j["area_mean_distance_mm"] = cdist.dot(area) / area.sum();
    j["area_rms_distance_mm"] = std::sqrt(cdist.cwiseProduct(cdist).dot(area) / area.sum());
    j["centroid_max_distance_mm"] = cdist.maxCoeff();
    j["area_mm2"] = area.sum();
    outputs.commit();
    std::cout << j.dump() << "\n";
    return 0;
  }
  outputs.commit();
  return 0;
}

}  // namespace cm::cli
