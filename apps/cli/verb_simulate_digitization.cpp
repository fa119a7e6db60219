// corticomap simulate digitization: synthetic scalp points, landmarks and the true head pose for
// registration benchmarks (registration/simulate_digitization.h).
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "io/read_mesh.h"
#include "registration/simulate_digitization.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

int run_simulate_digitization(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  const registration::DigitizationOptions d0;
  opts.add_options()("surface", po::value<std::string>()->required(), "virtual head surface, image coordinates (mm)")(
      "fiducials", po::value<std::string>()->required(),
      "fiducials JSON (nasion, lpa, rpa, landmarks_10_20) in the surface's frame "
      "(scripts/setup-anatomy.py writes meshes/fsaverage_fiducials.json)")(
      "misplacement", po::value<std::string>()->default_value(numbers_text({d0.max_translation, d0.max_rotation})),
      "max translation (mm),rotation (degrees)");
  add_struct_options(opts, d0);
  opts.add_options()("out-points", po::value<std::string>()->required(), "points CSV x,y,z (head-marker mm)")(
      "out-landmarks", po::value<std::string>()->required(), "landmarks CSV name,image_*,head_*")(
      "out-targets", po::value<std::string>(), "true C3, C4, Cz positions in both frames (for --targets)")(
      "truth", po::value<std::string>()->required(), "JSON with the true T_image_from_head and outlier indices");
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap simulate digitization --surface head.vtp --n 500 --noise 0.5 "
                    "--landmark-noise 3 --misplacement 20,20 --seed S --out-points p.csv --out-landmarks "
                    "lm.csv --truth truth.json",
                    opts, vm))
    return 0;
  OutputFiles outputs(option_paths(vm, {"surface", "fiducials"}),
                      option_paths(vm, {"out-points", "out-landmarks", "out-targets", "truth"}));
  registration::DigitizationOptions o;
  read_struct_options(vm, o);
  {
    std::stringstream in(vm["misplacement"].as<std::string>());
    char comma = 0;
    if (!(in >> o.max_translation >> comma >> o.max_rotation) || comma != ',' || o.max_translation < 0 ||
        o.max_rotation < 0)
      throw InputError("--misplacement: expected MM,DEGREES (two non-negative numbers)");
  }
  if (o.noise < 0 || o.landmark_noise < 0 || o.face_fraction < 0 || o.face_fraction > 1 || o.outlier_fraction < 0 ||
      o.outlier_fraction > 0.5)
    throw InputError("noise values must be >= 0, --face-fraction in [0, 1], --outliers in [0, 0.5]");
  const TriangleMesh surface = io::read_mesh(vm["surface"].as<std::string>());
  const registration::Fiducials fid = registration::read_fiducials(vm["fiducials"].as<std::string>());
  const registration::Digitization d = registration::simulate_digitization(surface, fid, o);

  std::vector<std::vector<double>> rows;
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) rows.push_back({d.points(i, 0), d.points(i, 1), d.points(i, 2)});
  write_csv(vm["out-points"].as<std::string>(), {"x", "y", "z"}, rows);
  registration::write_named_point_pairs(vm["out-landmarks"].as<std::string>(), d.landmarks);
  if (vm.count("out-targets")) registration::write_named_point_pairs(vm["out-targets"].as<std::string>(), d.targets);
  nlohmann::json j = d;
  j["seed"] = o.seed;
  write_output_text(vm["truth"].as<std::string>(), j.dump(2) + "\n");
  outputs.commit();
  std::cerr << "corticomap simulate digitization: " << o.n << " points, " << d.landmarks.names.size()
            << " landmarks, misplacement " << d.T_head_from_image.topRightCorner<3, 1>().norm() << " mm / "
            << Eigen::AngleAxisd(Eigen::Matrix3d(d.T_head_from_image.topLeftCorner<3, 3>())).angle() * 180 / M_PI
            << " degrees\n";
  return 0;
}

}  // namespace cm::cli
