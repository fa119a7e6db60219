#include "head_model_options.h"

#include "core/input_error.h"
#include "field/head_model_args.h"
#include "io/read_mesh.h"
#include "struct_options.h"

namespace cm::cli {

void add_head_model_options(boost::program_options::options_description& opts) {
  add_struct_options<field::HeadModelArgs>(opts);
  opts.add_options()("scalp", boost::program_options::value<std::string>(),
                     "instead of --sphere-centre/--sphere-radius: the scalp surface; each pose gets the least-squares "
                     "sphere through the scalp vertices within 50 mm of the coil origin");
}

field::HeadModel head_model_from_options(const boost::program_options::variables_map& vm) {
  field::HeadModelArgs h;
  read_struct_options(vm, h);
  if (vm.count("scalp") && field::parse_head_model(h.head_model) == field::HeadModelKind::Air)
    throw InputError("--scalp is for --head-model sphere (it fits the sphere)");
  if (vm.count("scalp")) h.scalp = io::read_mesh(vm["scalp"].as<std::string>()).vertices;
  return h.model();
}

}  // namespace cm::cli
