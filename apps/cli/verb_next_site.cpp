// corticomap next-site: the adaptive next coil site (mapping/next_site.h): rank candidate coil poses by how
// well one more pulse there would separate the leading candidate hotspots of the map so far.
#include <iostream>
#include <nlohmann/json.hpp>

#include "coil/load_coil.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "io/read_mesh.h"
#include "map_field_options.h"
#include "mapping/map_outputs.h"
#include "mapping/next_site.h"
#include "verbs.h"

namespace cm::cli {

int run_next_site(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  const mapping::NextSiteOptions d;
  opts.add_options()("cortex", po::value<std::string>()->required(), "cortex surface (mm)")(
      "coil", po::value<std::string>()->required(), "coil model (.json, .ccd, .tcd)")(
      "stimuli", po::value<std::string>()->required(), "the pulses so far: stimulation records CSV (as for map)")(
      "candidates", po::value<std::vector<std::string>>()->multitoken()->required(),
      "candidate poses: one or more `corticomap plan grid` JSON outputs (e.g. one per yaw)")(
      "muscle", po::value<std::string>()->default_value(d.muscle), "response column (default: the first)")(
      "stat", po::value<std::string>()->default_value(stats::statistic_name(d.map.statistics[0])),
      "statistic of the map whose leading vertices are separated (as map --stat, one name)")(
      "count", po::value<int>()->default_value(d.count), "number of poses returned, best first")(
      "leading", po::value<int>()->default_value(d.leading),
      "leading candidates: the map's best N vertices and those tied with them (without --bootstrap)")(
      "bootstrap", po::value<int>()->default_value(d.map.bootstrap),
      "B > 0: the leading candidates are the distinct hotspots of B bootstrap maps, weighted by frequency")(
      "seed", po::value<std::uint64_t>()->default_value(d.map.seed), "seed of --bootstrap")(
      "visited-mm", po::value<double>()->default_value(d.visited_mm),
      "a candidate with a pulse so far within this distance (mm) of its centre ...")(
      "visited-deg", po::value<double>()->default_value(d.visited_deg),
      "... and its handle within this angle (deg) ranks after all others (0 mm: off)")(
      "out", po::value<std::string>(), "ranked poses JSON (default: standard output)");
  add_map_field_options(opts);  // of the map; the criterion's fields are exact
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
  o.muscle = vm["muscle"].as<std::string>();
  o.map.statistics = {stats::parse_statistic(vm["stat"].as<std::string>())};
  o.count = vm["count"].as<int>();
  o.leading = vm["leading"].as<int>();
  o.map.bootstrap = vm["bootstrap"].as<int>();
  o.map.seed = vm["seed"].as<std::uint64_t>();
  o.visited_mm = vm["visited-mm"].as<double>();
  o.visited_deg = vm["visited-deg"].as<double>();
  map_field_options(vm, o.map);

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
