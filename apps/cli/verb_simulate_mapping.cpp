// corticomap simulate mapping: a synthetic motor-mapping session on real anatomy.
#include <iostream>
#include <sstream>

#include "coil/load_coil.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "io/read_mesh.h"
#include "mapping/map_options.h"
#include "mapping/simulate_mapping.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

int run_simulate_mapping(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("cortex", po::value<std::string>()->required(), "cortex surface (mm)")(
      "scalp", po::value<std::string>()->required(), "scalp surface in the same frame (mm)")(
      "coil", po::value<std::string>()->required(), "coil model")("hotspot-vertex", po::value<int>(),
                                                                  "planted hotspot: a cortex vertex index")(
      "hotspot-mm", po::value<std::string>(), "planted hotspot: the cortex vertex nearest to x,y,z (mm)")(
      "out", po::value<std::string>()->required(), "stimulation records CSV")(
      "truth", po::value<std::string>(), "also write the planted hotspot as JSON {hotspot_vertex, hotspot_mm}");
  add_struct_options<mapping::MappingSimulation>(opts);
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap simulate mapping --cortex M --scalp S --coil C (--hotspot-vertex V | "
                    "--hotspot-mm x,y,z) --n N --seed K [--noise sigma] --out stimuli.csv",
                    opts, vm))
    return 0;
  if (vm.count("hotspot-vertex") == vm.count("hotspot-mm"))
    throw InputError("give exactly one of --hotspot-vertex and --hotspot-mm");
  OutputFiles outputs(option_paths(vm, {"cortex", "scalp", "coil"}), option_paths(vm, {"out", "truth"}));
  TriangleMesh cortex = io::read_mesh(vm["cortex"].as<std::string>());
  TriangleMesh scalp = io::read_mesh(vm["scalp"].as<std::string>());
  coil::Coil coil = coil::load_coil(vm["coil"].as<std::string>());
  mapping::MappingSimulation s;
  if (vm.count("hotspot-vertex")) {
    s.hotspot_vertex = vm["hotspot-vertex"].as<int>();
  } else {
    std::stringstream in(vm["hotspot-mm"].as<std::string>());
    Eigen::Vector3d p;
    char c1 = 0, c2 = 0;
    if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',')
      throw InputError("--hotspot-mm: expected x,y,z in mm");
    s.hotspot_vertex = mapping::nearest_vertex(cortex, p);
  }
  read_struct_options(vm, s);
  mapping::StimulationRecords r = mapping::simulate_mapping(cortex, scalp, coil, s);
  mapping::write_stimulation_records(vm["out"].as<std::string>(), r);
  if (vm.count("truth")) {
    std::ostringstream j;
    j.precision(10);
    const Eigen::Vector3d h = cortex.vertices.row(s.hotspot_vertex);
    j << "{\"hotspot_vertex\": " << s.hotspot_vertex << ", \"hotspot_mm\": [" << h.x() << ", " << h.y() << ", " << h.z()
      << "], \"n_pulses\": " << s.n_pulses << ", \"seed\": " << s.seed << "}\n";
    write_output_text(vm["truth"].as<std::string>(), j.str());
  }
  outputs.commit();
  std::cerr << "corticomap simulate mapping: " << s.n_pulses << " pulses, planted hotspot vertex " << s.hotspot_vertex
            << " at (" << cortex.vertices.row(s.hotspot_vertex) << ") mm\n";
  return 0;
}

}  // namespace cm::cli
