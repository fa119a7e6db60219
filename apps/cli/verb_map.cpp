// corticomap map: motor-cortex maps from coil poses and muscle responses ([Matthaeus2008] ch. 4).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coil/load_coil.h"
#include "core/ends_with.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "head_model_options.h"
#include "io/nifti_file.h"
#include "io/read_mesh.h"
#include "mapping/map_options.h"
#include "mapping/map_outputs.h"
#include "mapping/motor_map.h"
#include "mapping/regular_grid_cortex.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

int run_map(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("cortex", po::value<std::string>(),
                     "cortex surface (.vtp .vtk .stl .ply .obj .gii[.gz], FreeSurfer lh.pial)")(
      "grid", po::value<std::string>(),
      "instead of a surface: a regular grid 'xmin,xmax,ymin,ymax,zmin,zmax,spacing' (mm), written as NIfTI "
      "([Matthaeus2008] 4.5.2.1)")("stimuli", po::value<std::string>()->required(),
                                   "stimulation records CSV (pose columns, optional didt, one column per muscle)")(
      "coil", po::value<std::string>()->required(), "coil model (.json, .ccd, .tcd)")(
      "out", po::value<std::string>()->required(), "output: MAP.vtp (surface) or MAP.nii[.gz] (grid)")(
      "summary", po::value<std::string>(), "summary JSON: hotspots, values, unique-maximum regions, timings");
  add_struct_options<mapping::MapOptions>(opts);
  add_head_model_options(opts);
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap map (--cortex MESH | --grid SPEC) --stimuli STIM.csv --coil COIL [--stat kendall] "
                    "[--quantity magnitude] [--field grid] [--response-kind amplitude] [--device auto] "
                    "[--permutations N] [--bootstrap B] [--seed S] "
                    "[--head-model sphere --field exact (--scalp MESH | --sphere-centre x,y,z --sphere-radius R)] "
                    "--out MAP.vtp [--summary S.json]",
                    opts, vm))
    return 0;
  if (vm.count("cortex") == vm.count("grid")) throw InputError("give exactly one of --cortex and --grid");
  OutputFiles outputs(option_paths(vm, {"cortex", "stimuli", "coil", "scalp"}), option_paths(vm, {"out", "summary"}));
  mapping::MapOptions o;
  read_struct_options(vm, o);
  if (!(o.grid_spacing > 0)) throw InputError("--grid-spacing must be positive");
  if (!std::isfinite(o.no_response_value)) throw InputError("--no-response-value must be a finite number");
  o.head_model = head_model_from_options(vm);
  const std::string out_path = vm["out"].as<std::string>();

  TriangleMesh cortex;
  mapping::RegularGrid grid;
  const bool on_grid = vm.count("grid") > 0;
  if (on_grid) {
    if (!ends_with(out_path, ".nii") && !ends_with(out_path, ".nii.gz"))
      throw InputError("--out: a --grid map is written as NIfTI (.nii or .nii.gz), got '" + out_path + "'");
    if (o.quantity != mapping::FieldQuantity::Magnitude)
      throw InputError("--quantity " + mapping::field_quantity_name(o.quantity) +
                       " needs surface normals: use --cortex");
    grid = mapping::parse_regular_grid(vm["grid"].as<std::string>());
    cortex = mapping::regular_grid_cortex(grid);
  } else {
    if (!ends_with(out_path, ".vtp"))
      throw InputError("--out: a surface map is written as .vtp, got '" + out_path + "'");
    cortex = io::read_mesh(vm["cortex"].as<std::string>());
  }
  mapping::StimulationRecords records = mapping::read_stimulation_records(vm["stimuli"].as<std::string>());
  coil::Coil coil = coil::load_coil(vm["coil"].as<std::string>());

  if (on_grid && o.statistics.size() * records.muscles.size() != 1)  // checked before computing
    throw InputError("a NIfTI map holds one statistic of one muscle: choose one --stat and one response column");
  const mapping::MapResult result = mapping::run_map(cortex, records, coil, o);
  const mapping::MotorMap& map = result.map;
  const std::vector<mapping::Hotspot>& hotspots = result.hotspots;
  for (const auto& w : map.warnings) std::cerr << "corticomap map: warning: " << w << "\n";
  if (on_grid) {
    io::write_nifti(out_path, map.layers[0].values, {grid.min.x(), grid.min.y(), grid.min.z()},
                    {grid.spacing, grid.spacing, grid.spacing}, {grid.nx, grid.ny, grid.nz});
  } else {
    mapping::write_map_vtp(out_path, cortex, map);
  }
  if (vm.count("summary")) write_output_text(vm["summary"].as<std::string>(), nlohmann::json(result).dump(2) + "\n");
  outputs.commit();
  for (size_t k = 0; k < map.layers.size(); ++k)
    std::cerr << "corticomap map: " << mapping::layer_name(map.layers[k]) << " hotspot vertex " << hotspots[k].vertex
              << " at (" << hotspots[k].position_mm.transpose() << ") mm, value " << hotspots[k].value << ", "
              << hotspots[k].n_max_regions << " region(s) within 5 %\n";
  return 0;
}

}  // namespace cm::cli
