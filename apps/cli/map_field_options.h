#pragma once
// The field and statistics options shared by `map` and `next-site`: --quantity, --field, --grid-spacing,
// --far-field, --response-kind, --device, with the defaults of mapping::MapOptions.
#include <boost/program_options.hpp>

#include "mapping/motor_map.h"

namespace cm::cli {

void add_map_field_options(boost::program_options::options_description& opts);

// Sets o.quantity, field, grid_spacing (InputError unless positive), far_field, kind and device.
void map_field_options(const boost::program_options::variables_map& vm, mapping::MapOptions& o);

}  // namespace cm::cli
