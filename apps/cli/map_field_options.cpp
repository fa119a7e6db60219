#include "map_field_options.h"

#include "core/input_error.h"

namespace cm::cli {

void add_map_field_options(boost::program_options::options_description& opts) {
  namespace po = boost::program_options;
  const mapping::MapOptions d;
  opts.add_options()("quantity", po::value<std::string>()->default_value(mapping::field_quantity_name(d.quantity)),
                     "field quantity: magnitude|normal|tangential")(
      "field", po::value<std::string>()->default_value(mapping::field_mode_name(d.field)),
      "grid (1.5 mm trilinear table of the coil, exact outside it) or exact")(
      "grid-spacing", po::value<double>()->default_value(d.grid_spacing),
      "spacing (mm) of the coil's field table for --field grid")(
      "far-field", po::value<std::string>()->default_value(mapping::far_field_name(d.far_field)),
      "rings of the exact field: multipole (coaxial windings by their multipole sum where the point is "
      ">= 1.5 x their largest radius away, to working precision) or direct (every ring's closed form)")(
      "response-kind", po::value<std::string>()->default_value(stats::response_kind_name(d.kind)),
      "amplitude (MEP) or threshold (|tau|, |rho|)")(
      "device", po::value<std::string>()->default_value(field::device_name(d.device)), "auto|cpu|opencl");
}

void map_field_options(const boost::program_options::variables_map& vm, mapping::MapOptions& o) {
  o.quantity = mapping::parse_field_quantity(vm["quantity"].as<std::string>());
  o.field = mapping::parse_field_mode(vm["field"].as<std::string>());
  o.grid_spacing = vm["grid-spacing"].as<double>();
  o.far_field = mapping::parse_far_field(vm["far-field"].as<std::string>());
  if (!(o.grid_spacing > 0)) throw InputError("--grid-spacing must be positive");
  o.kind = stats::parse_response_kind(vm["response-kind"].as<std::string>());
  o.device = field::parse_device(vm["device"].as<std::string>());
}

}  // namespace cm::cli
