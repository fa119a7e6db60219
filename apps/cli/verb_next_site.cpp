// corticomap next-site: the adaptive next coil site (mapping/next_site.h): rank candidate coil poses by how
// well one more pulse there would separate the leading candidate hotspots of the map so far.
#include <iostream>
#include <nlohmann/json.hpp>

#include "coil/load_coil.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "io/read_mesh.h"
#include "mapping/map_options.h"
#include "mapping/map_outputs.h"
#include "mapping/next_site.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

namespace {
// next-site's own options and those of its map's field (the criterion's fields are exact); its --stat
// (one name), --bootstrap and --seed have their own help.
const std::vector<std::string> kOwnOptions = {"muscle",      "count",         "leading", "visited_mm",
                                              "visited_deg", "quantity",      "field",   "grid_spacing",
                                              "far_field",   "response_kind", "device"};
}  // namespace

int run_next_site(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  const mapping::NextSiteOptions d;
  opts.add_options()("cortex", po::value<std::string>()->required(), "cortex surface (mm)")(
      "coil", po::value<std::string>()->required(), "coil model (.json, .ccd, .tcd)")(
      "stimuli", po::value<std::string>()->required(), "the pulses so far: stimulation records CSV (as for map)")(
      "candidates", po::value<std::vector<std::string>>()->multitoken()->required(),
      "candidate poses: one or more `corticomap plan grid` JSON outputs (e.g. one per yaw)")(
      "stat", po::value<std::string>()->default_value(stats::statistic_name(d.map.statistics[0])),
      "statistic of the map whose leading vertices are separated (as map --stat, one name)")(
      "bootstrap", po::value<int>()->default_value(d.map.bootstrap),
      "B > 0: the leading candidates are the distinct hotspots of B bootstrap maps, weighted by frequency")(
      "seed", po::value<std::uint64_t>()->default_value(d.map.seed), "seed of --bootstrap")(
      "out", po::value<std::string>(), "ranked poses JSON (default: standard output)");
  add_struct_options(opts, d, kOwnOptions);
  po::variables_map vm;
  if (parse_options(
          args,
          "corticomap next-site --cortex MESH --coil COIL --stimuli SO_FAR.csv --candidates GRID.json "
          "[GRID2.json ...] [--muscle M] [--stat kendall] [--count 5] [--leading 32] [--bootstrap B] [--visited-mm 2] "
          "[--out RANKED.json]",
          opts, vm))
    return 0;
  std::vector<NamedPath> inputs = option_paths(vm, {"cortex", "coil", "stimuli"});
  for (const auto& c : vm["candidates"].as<std::vector<std::string>>()) inputs.push_back({"--candidates", c});
  OutputFiles outputs(inputs, option_paths(vm, {"out"}, true));
  mapping::NextSiteOptions o;
  read_struct_options(vm, o, kOwnOptions);
  if (!(o.map.grid_spacing > 0)) throw InputError("--grid-spacing must be positive");
  o.map.statistics = {stats::parse_statistic(vm["stat"].as<std::string>())};
  o.map.bootstrap = vm["bootstrap"].as<int>();
  o.map.seed = vm["seed"].as<std::uint64_t>();

  const mapping::CandidateSites candidates =
      mapping::read_candidate_sites(vm["candidates"].as<std::vector<std::string>>());
  const TriangleMesh cortex = io::read_mesh(vm["cortex"].as<std::string>());
  const mapping::StimulationRecords records = mapping::read_stimulation_records(vm["stimuli"].as<std::string>());
  const coil::Coil coil = coil::load_coil(vm["coil"].as<std::string>());
  const mapping::NextSiteResult r = mapping::next_site(cortex, records, coil, candidates, o);
  for (const auto& w : r.warnings) std::cerr << "corticomap next-site: warning: " << w << "\n";
  const std::string text = nlohmann::json(r).dump(2) + "\n";
  if (vm.count("out"))
    write_output_text(vm["out"].as<std::string>(), text);
  else
    std::cout << text;
  outputs.commit();
  const auto& best = r.ranked.front();
  std::cerr << "corticomap next-site: best of " << r.n_candidates << " candidates: " << best.file << " target "
            << best.index << " (concordance " << best.concordance << "); map hotspot vertex " << r.hotspot.vertex
            << " from " << r.n_pulses << " pulses\n";
  return 0;
}

}  // namespace cm::cli
