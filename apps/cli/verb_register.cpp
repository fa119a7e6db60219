// corticomap register: head-to-image registration ([Matthaeus2008] §3.3.3): landmark transform (Horn) as
// start, ICP of the digitised points to the surface, 3 x RMS outlier deletion until none is left.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/output_files.h"
#include "io/read_mesh.h"
#include "registration/icp_registration.h"
#include "registration/landmark_file.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

int run_register(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("surface", po::value<std::string>()->required(), "virtual head surface, image coordinates (mm)")(
      "points", po::value<std::string>()->required(), "digitised scalp points CSV x,y,z (head-marker mm)")(
      "landmarks", po::value<std::string>()->required(),
      "landmarks CSV name,image_x,image_y,image_z,head_x,head_y,head_z (mm), at least 3")(
      "targets", po::value<std::string>(), "optional true target positions, same columns: target errors")(
      "out", po::value<std::string>()->required(), "result JSON ('-': stdout)");
  add_struct_options<registration::IcpOptions>(opts);
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap register --surface head.vtp --points digitized.csv --landmarks lm.csv "
                    "--out reg.json [--targets targets.csv]",
                    opts, vm))
    return 0;
  OutputFiles outputs(option_paths(vm, {"surface", "points", "landmarks", "targets"}), option_paths(vm, {"out"}, true));
  const TriangleMesh surface = io::read_mesh(vm["surface"].as<std::string>());
  const PointMatrix points = registration::read_xyz_points(vm["points"].as<std::string>());
  const std::string lm_path = vm["landmarks"].as<std::string>();
  const registration::NamedPointPairs lm = registration::read_named_point_pairs(lm_path);
  registration::IcpOptions o;
  read_struct_options(vm, o);

  const auto t0 = std::chrono::steady_clock::now();
  registration::LandmarkTransform start;
  try {
    start = registration::landmark_transform(lm.head, lm.image, lm.names);
  } catch (const InputError& e) {
    throw_input_error(lm_path, 0, e.what());
  }
  const registration::SurfaceClosestPoint tree(surface);
  const registration::IcpResult r = registration::icp(tree, points, start.T, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j = registration::HeadRegistration{start, r};
  if (vm.count("targets")) {
    const registration::NamedPointPairs t = registration::read_named_point_pairs(vm["targets"].as<std::string>());
    const Eigen::VectorXd e = registration::target_errors(r.T, t.head, t.image);
    for (size_t i = 0; i < t.names.size(); ++i) j["target_errors_mm"][t.names[i]] = e(Eigen::Index(i));
    j["target_error_mean_mm"] = e.size() ? e.mean() : 0.0;
    j["target_error_max_mm"] = e.size() ? e.maxCoeff() : 0.0;
  }
  write_output_text(vm["out"].as<std::string>(), j.dump(2) + "\n");
  outputs.commit();
  std::cerr << "corticomap register: landmark FRE " << start.fre_rms << " mm; ICP " << r.iterations << " iterations in "
            << r.rounds << " runs, " << r.outliers << " outliers deleted; inlier RMS " << r.rms << " mm, max " << r.max
            << " mm; " << seconds << " s\n";
  return 0;
}

}  // namespace cm::cli
