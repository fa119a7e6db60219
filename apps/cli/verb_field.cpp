// corticomap field: E, B or A of a coil at points.
#include <iostream>

#include "coil/load_coil.h"
#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/rigid_transform.h"
#include "field/field_at_points.h"
#include "field/read_points.h"
#include "head_model_options.h"
#include "verbs.h"

namespace cm::cli {

int run_field(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("coil", po::value<std::string>()->required(), "coil model (.json, .ccd, .tcd)")(
      "points", po::value<std::string>()->required(), "CSV with header x,y,z (mm, world frame)")(
      "pose", po::value<std::string>(),
      "coil pose ^W T_C: 4 rows of 4 numbers (default identity: points in the coil frame)")(
      "didt", po::value<double>()->default_value(1e6), "dI/dt in A/s for E (1e6 = 1 A/us)")(
      "current", po::value<double>()->default_value(1.0), "coil current in A for B and A")(
      "quantity", po::value<std::string>()->default_value("E"), "E (V/m), B (T) or A (T*m)")(
      "field", po::value<std::string>()->default_value("exact"),
      "exact elements, or grid (trilinear in a 1.5 mm coil-frame grid, exact outside it)")(
      "device", po::value<std::string>()->default_value("auto"), "auto, cpu (double) or opencl (float)")(
      "out", po::value<std::string>()->required(), "output CSV: x,y,z,<Q>x,<Q>y,<Q>z ('-': stdout)");
  add_head_model_options(opts);
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap field --coil FILE --points P.csv [--pose POSE.csv] [--didt 1e6] "
                    "[--quantity E|B|A] [--device auto|cpu|opencl] [--head-model air|sphere "
                    "(--sphere-centre x,y,z --sphere-radius R | --scalp MESH)] --out OUT.csv",
                    opts, vm))
    return 0;
  OutputFiles outputs(option_paths(vm, {"coil", "points", "pose", "scalp"}), option_paths(vm, {"out"}, true));
  field::FieldRequest request;
  request.quantity = field::parse_quantity(vm["quantity"].as<std::string>());
  request.device = field::parse_device(vm["device"].as<std::string>());
  request.didt = vm["didt"].as<double>();
  request.current = vm["current"].as<double>();
  request.head_model = head_model_from_options(vm);
  const std::string mode = vm["field"].as<std::string>();
  if (mode != "exact" && mode != "grid") throw InputError("--field: expected exact or grid, got '" + mode + "'");
  coil::Coil coil = coil::load_coil(vm["coil"].as<std::string>());
  PointMatrix points = field::read_points_csv(vm["points"].as<std::string>());
  Eigen::Matrix4d pose = vm.count("pose") ? read_pose_file(vm["pose"].as<std::string>()) : Eigen::Matrix4d::Identity();
  const PointMatrix f = field::field_at_points(coil, points, pose, request, mode == "grid");
  const std::string q = field::quantity_name(request.quantity);
  std::vector<std::vector<double>> rows(points.rows());
  for (int i = 0; i < points.rows(); ++i)
    rows[i] = {points(i, 0), points(i, 1), points(i, 2), f(i, 0), f(i, 1), f(i, 2)};
  write_csv(vm["out"].as<std::string>(), {"x", "y", "z", q + "x", q + "y", q + "z"}, rows);
  outputs.commit();
  return 0;
}

}  // namespace cm::cli
