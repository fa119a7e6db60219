// Loading and the colour / marker rules of the viewer (see view_data.h).
#include "view_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "coil/load_coil.h"
#include "core/input_error.h"
#include "core/json_file.h"
#include "io/read_mesh.h"
#include "mapping/field_matrix.h"
#include "stats/statistic.h"

namespace cm::viewer {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

nlohmann::json read_summary(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  if (!j.is_object() || !j.contains("maps") || !j["maps"].is_array())
    throw_input_error(path, 0, "expected a map summary with a \"maps\" list (corticomap map --summary)");
  return j;
}

}  // namespace

ArrayName parse_array_name(const std::string& name) {
  ArrayName out;
  const auto cut = name.rfind('_');
  if (cut == std::string::npos || cut == 0) return out;
  const std::string stat = name.substr(cut + 1);
  for (auto s : stats::known_statistics()) {
    if (stats::statistic_name(s) == stat) {
      out.muscle = name.substr(0, cut);
      out.stat = stat;
      out.best_is_maximum = stats::hotspot_is_maximum(s);
    }
  }
  return out;
}

ViewData load_view_data(const ViewInputs& in) {
  ViewData d;
  d.map_path = in.map_path;
  long n_points = 0;
  io::PointArrays all;
  try {
    d.cortex = io::read_mesh(in.map_path);
    all = io::read_vtp_arrays(in.map_path, &n_points);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) +
                     "; the map must be a .vtp surface with point arrays such as "
                     "APB_kendall, as 'corticomap map --out MAP.vtp' writes");
  }
  for (auto& [name, values] : all) {
    if (static_cast<long>(values.size()) != n_points) continue;  // vector arrays are not shown
    d.names.push_back(name);
    d.arrays[name] = std::move(values);
  }
  if (d.names.empty())
    throw_input_error(in.map_path, 0,
                      "the map has no scalar point arrays to show (expected e.g. APB_kendall "
                      "from 'corticomap map')");
  if (!in.head_path.empty()) {
    try {
      d.head = io::read_mesh(in.head_path);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) +
                       "; --head reads .vtp .vtk .stl .ply .obj .gii .gii.gz and FreeSurfer "
                       "surfaces (lh.pial)");
    }
  }
  if (!in.stimuli_path.empty()) d.records = mapping::read_stimulation_records(in.stimuli_path);
  if (!in.summary_path.empty()) d.summary = read_summary(in.summary_path);
  if (!in.coil_path.empty()) d.coil = coil::load_coil(in.coil_path);
  return d;
}

int array_index(const ViewData& data, const std::string& name) {
  const auto it = std::find(data.names.begin(), data.names.end(), name);
  if (it == data.names.end())
    throw_input_error(data.map_path, 0, "--array " + name + ": no such point array; available: " + joined(data.names));
  return static_cast<int>(it - data.names.begin());
}

int default_array(const ViewData& data) {
  for (size_t i = 0; i < data.names.size(); ++i)
    if (parse_array_name(data.names[i]).stat == "kendall") return static_cast<int>(i);
  return 0;
}

int next_array(const ViewData& data, int current, bool by_muscle, int step) {
  const ArrayName now = parse_array_name(data.names[current]);
  if (now.stat.empty()) return current;
  const int n = static_cast<int>(data.names.size());
  for (int k = 1; k < n; ++k) {
    const int i = ((current + step * k) % n + n) % n;
    const ArrayName a = parse_array_name(data.names[i]);
    if (a.stat.empty()) continue;
    if (by_muscle ? (a.stat == now.stat && a.muscle != now.muscle) : (a.muscle == now.muscle && a.stat != now.stat))
      return i;
  }
  return current;
}

double default_floor(bool best_is_maximum) { return best_is_maximum ? 0.15 : 0.02; }

ColourRange colour_range(const std::vector<double>& values, bool best_is_maximum, double floor) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  ColourRange r;
  r.best_is_maximum = best_is_maximum;
  if (!(lo <= hi)) return r;  // no finite value: [0, 1]
  if (best_is_maximum) {
    r.hi = hi;
    r.lo = hi - floor * std::abs(hi);
  } else {
    r.lo = lo;
    r.hi = lo + floor * (hi - lo);
  }
  if (!(r.hi > r.lo)) {  // constant map, or a maximum of 0
    const double pad = std::max(1e-12, 1e-6 * std::abs(best_is_maximum ? hi : lo));
    if (best_is_maximum)
      r.lo = r.hi - pad;
    else
      r.hi = r.lo + pad;
  }
  return r;
}

int hotspot_vertex(const ViewData& data, int array) {
  const std::string& name = data.names[array];
  const ArrayName a = parse_array_name(name);
  const auto& values = data.arrays.at(name);
  if (data.summary && !a.stat.empty()) {
    for (const auto& m : (*data.summary)["maps"]) {
      if (m.value("muscle", "") == a.muscle && m.value("stat", "") == a.stat && m.contains("hotspot_vertex")) {
        const int v = m["hotspot_vertex"].get<int>();
        if (v >= 0 && v < static_cast<int>(values.size())) return v;
      }
    }
  }
  int best = 0;
  for (int i = 1; i < static_cast<int>(values.size()); ++i) {
    const bool better = a.best_is_maximum ? values[i] > values[best] : values[i] < values[best];
    if (better || !std::isfinite(values[best])) best = i;
  }
  return best;
}

int response_column(const mapping::StimulationRecords& records, const std::string& muscle) {
  const auto it = std::find(records.muscles.begin(), records.muscles.end(), muscle);
  return it == records.muscles.end() ? 0 : static_cast<int>(it - records.muscles.begin());
}

int strongest_site(const mapping::StimulationRecords& records, int column) {
  int best = 0;
  for (int i = 1; i < records.responses.rows(); ++i)
    if (records.responses(i, column) > records.responses(best, column)) best = i;
  return best;
}

std::string summary_quantity(const ViewData& data) {
  if (data.summary && data.summary->contains("quantity") && (*data.summary)["quantity"].is_string())
    return (*data.summary)["quantity"].get<std::string>();
  return "magnitude";
}

std::vector<double> field_at_vertex(const ViewData& data, int vertex, const std::string& quantity) {
  mapping::FieldMatrixInput in;
  in.coil = &*data.coil;
  in.poses = data.records->poses;
  in.didt = data.records->didt;
  in.quantity = mapping::parse_field_quantity(quantity);
  PointMatrix p = data.cortex.vertices.row(vertex);
  PointMatrix n = data.cortex.normals.row(vertex);
  std::vector<double> x(in.poses.size());
  mapping::field_matrix_cpu(in, p, n, x.data());
  return x;
}

}  // namespace cm::viewer
