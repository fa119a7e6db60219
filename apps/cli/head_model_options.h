#pragma once
// The head-model options shared by `field` and `map`: --head-model air|sphere, --sphere-centre,
// --sphere-radius and --scalp (a surface the sphere is fitted to), and the model they describe.
#include <boost/program_options.hpp>

#include "field/head_model.h"

namespace cm::cli {

void add_head_model_options(boost::program_options::options_description& opts);

// Reads --scalp when it is needed; field::make_head_model checks the combination.
field::HeadModel head_model_from_options(const boost::program_options::variables_map& vm);

}  // namespace cm::cli
