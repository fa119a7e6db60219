#pragma once
// What the viewer shows, read from files and checked: the map (cortex + point arrays), the
// optional head surface, stimulation records, summary JSON and coil; and the pure rules that
// decide colours and markers (no rendering here).
//   map arrays     "<muscle>_<stat>" (stat: kendall pearson ratio nmi cog), or others
//                  (field_mean, field_max: treated as "larger is better")
//   colour range   [Matthaeus2008] §4.5.2 (Figs 4.9-4.12): statistics are coloured from 15 % below the
//                  maximum (floor = 0.15) up to the maximum, lower values grey; CoG maps
//                  (normalised distance, best = minimum) from the minimum up to floor x range
//                  ([Matthaeus2008]: 0 .. 0.02 of the scaled distance), higher values grey.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "coil/coil.h"
#include "core/triangle_mesh.h"
#include "io/vtp_file.h"
#include "mapping/stimulation_records.h"

namespace cm::viewer {

struct ArrayName {
  std::string muscle;  // "" when the name is not <muscle>_<stat>
  std::string stat;    // statistic name, or "" for other arrays
  bool best_is_maximum = true;
};

// Splits at the last '_' when the suffix is a statistic name (stats/statistic.h).
ArrayName parse_array_name(const std::string& name);

struct ViewInputs {
  std::string map_path, head_path, stimuli_path, summary_path, coil_path;
};

struct ViewData {
  TriangleMesh cortex;
  std::vector<std::string> names;  // scalar point arrays, file (alphabetical) order
  io::PointArrays arrays;          // only the scalar ones
  std::optional<TriangleMesh> head;
  std::optional<mapping::StimulationRecords> records;
  std::optional<nlohmann::json> summary;
  std::optional<coil::Coil> coil;
  std::string map_path;
};

// Reads every given file; throws cm::InputError naming the file. A map without scalar arrays
// is an error (the message says so).
ViewData load_view_data(const ViewInputs& in);

// The index of `name` in data.names; throws InputError listing the available arrays.
int array_index(const ViewData& data, const std::string& name);

// Default array: the first "<muscle>_kendall", else the first array.
int default_array(const ViewData& data);

// Next array (step +1 / -1) that keeps the statistic and changes the muscle (by_muscle) or
// keeps the muscle and changes the statistic; `current` when there is none.
int next_array(const ViewData& data, int current, bool by_muscle, int step);

struct ColourRange {
  double lo = 0, hi = 1;        // the lookup table's range; outside it: grey
  bool best_is_maximum = true;  // true: top colour at hi, below lo grey; false: top at lo
};

// floor: fraction (> 0) as in the header comment. Non-finite values are ignored; a constant
// map gets a small range around its value.
ColourRange colour_range(const std::vector<double>& values, bool best_is_maximum, double floor);

// The default floor of a statistic: 0.15, or 0.02 for CoG maps.
double default_floor(bool best_is_maximum);

// The hotspot vertex of an array: the summary's hotspot_vertex for that muscle and statistic
// when the summary has it, otherwise the best value (ties: lowest index).
int hotspot_vertex(const ViewData& data, int array);

// The column of `muscle` in the records, or 0 (the first muscle) when it has none.
int response_column(const mapping::StimulationRecords& records, const std::string& muscle);

// The pulse with the largest response in column `column` (ties: the first).
int strongest_site(const mapping::StimulationRecords& records, int column);

// The field quantity the map was made with (summary "quantity"), "magnitude" without one.
std::string summary_quantity(const ViewData& data);

// x_i(p) of every pulse at vertex p (Eq. 4.1), exact field of the coil, quantity as named
// (magnitude | normal | tangential). Needs records and coil.
std::vector<double> field_at_vertex(const ViewData& data, int vertex, const std::string& quantity);

}  // namespace cm::viewer
