#include "head_model_options.h"

#include "core/input_error.h"
#include "io/read_mesh.h"
#include "verbs.h"

namespace cm::cli {

void add_head_model_options(boost::program_options::options_description& opts) {
  namespace po = boost::program_options;
  opts.add_options()(
      "head-model", po::value<std::string>()->default_value(field::head_model_name(field::HeadModel{}.kind)),
      "air (E = -dA/dt of the coil) or sphere (total E in a homogeneous sphere, with the surface-charge field; "
      "exact field only)")("sphere-centre", po::value<std::string>(), "sphere centre x,y,z (mm, world/mesh frame)")(
      "sphere-radius", po::value<double>(), "sphere radius (mm); points must lie inside it, the coil outside")(
      "scalp", po::value<std::string>(),
      "instead of --sphere-centre/--sphere-radius: the scalp surface; each pose "
      "gets the least-squares sphere through the scalp vertices within 50 mm of the coil origin");
}

field::HeadModel head_model_from_options(const boost::program_options::variables_map& vm) {
  const field::HeadModelKind kind = field::parse_head_model(vm["head-model"].as<std::string>());
  std::optional<Eigen::Vector3d> centre;
  if (vm.count("sphere-centre")) {
    const std::vector<double> c = option_numbers(vm, "sphere-centre", 3);
    centre = Eigen::Vector3d(c[0], c[1], c[2]);
  }
  std::optional<double> radius;
  if (vm.count("sphere-radius")) radius = vm["sphere-radius"].as<double>();
  TriangleMesh scalp;
  const bool fit = vm.count("scalp") > 0;
  if (fit && kind == field::HeadModelKind::Air)
    throw InputError("--scalp is for --head-model sphere (it fits the sphere)");
  if (fit) scalp = io::read_mesh(vm["scalp"].as<std::string>());
  return field::make_head_model(kind, centre, radius, fit ? &scalp.vertices : nullptr);
}

}  // namespace cm::cli
