#include "coil/coil_tcd.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "coil/base64_zlib.h"
#include "coil/coil_nifti.h"
#include "coil/json_fields.h"
#include "core/input_error.h"
#include "core/limits.h"

namespace cm::coil {
namespace {

using nlohmann::json;

std::string file_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string fmt(const Eigen::Vector3d& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) + ")"; }

int json_index(const json& v, size_t size, const std::string& path, const std::string& where, const char* what) {
  if (!v.is_number_integer() || v.get<long>() < 0 || v.get<long>() >= static_cast<long>(size))
    json_error(path, where,
               std::string("expected an index into ") + what + " (0.." + std::to_string(long(size) - 1) + "), found " +
                   v.dump().substr(0, 40));
  return v.get<int>();
}

// (N, 3) array: nested lists, or base64 of zlib-compressed float64.
// At most max_rows rows (decompression stops there: zlib bombs).
std::vector<Eigen::Vector3d> read_array3(const json& v, const std::string& path, const std::string& where,
                                         size_t max_rows) {
  std::vector<Eigen::Vector3d> out;
  if (v.is_string()) {
    std::vector<double> flat;
    try {
      flat = decode_base64_zlib_doubles(v.get<std::string>(), 3 * max_rows);
    } catch (const std::invalid_argument& e) {
      json_error(path, where, std::string("expected base64 of zlib-compressed float64 (") + e.what() + ")");
    }
    if (flat.size() % 3 != 0)
      json_error(path, where, "decoded " + std::to_string(flat.size()) + " float64 values, not a multiple of 3");
    for (size_t i = 0; i < flat.size(); i += 3) out.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  } else if (v.is_array()) {
    if (v.size() > max_rows)
      json_error(path, where,
                 std::to_string(v.size()) + " rows, more than the " + std::to_string(max_rows) + " allowed");
    for (size_t i = 0; i < v.size(); ++i) out.push_back(json_vec3(v[i], path, where + ", row " + std::to_string(i)));
  } else {
    json_error(path, where, "expected an (N, 3) array: nested lists or a base64 string");
  }
  return out;
}

struct Stimulator {
  std::string name;
  std::optional<double> max_didt;
};

struct Deformation {
  Eigen::Matrix4d matrix;
  std::string description;
};

std::vector<Stimulator> read_stimulators(const json& doc, const std::string& path) {
  std::vector<Stimulator> out;
  auto it = doc.find("stimulatorList");
  if (it == doc.end()) return out;
  if (!it->is_array()) json_error(path, "stimulatorList", "expected an array");
  for (size_t i = 0; i < it->size(); ++i) {
    const json& s = (*it)[i];
    std::string where = "stimulatorList[" + std::to_string(i) + "]";
    if (!s.is_object()) json_error(path, where, "expected an object");
    Stimulator st;
    if (auto n = s.find("name"); n != s.end() && n->is_string()) st.name = n->get<std::string>();
    if (auto m = s.find("maxdIdt"); m != s.end() && !m->is_null()) {
      double d = json_number(*m, path, where + ", key 'maxdIdt'");
      if (!(d > 0)) json_error(path, where + ", key 'maxdIdt'", "expected a positive dI/dt in A/s");
      st.max_didt = d;
    }
    out.push_back(st);
  }
  return out;
}

std::vector<Deformation> read_deformations(const json& doc, const std::string& path) {
  std::vector<double> range_initial;
  if (auto it = doc.find("deformRangeList"); it != doc.end()) {
    if (!it->is_array()) json_error(path, "deformRangeList", "expected an array");
    for (size_t i = 0; i < it->size(); ++i) {
      std::string where = "deformRangeList[" + std::to_string(i) + "]";
      range_initial.push_back(
          json_number(json_require((*it)[i], "initial", path, where), path, where + ", key 'initial'"));
    }
  }
  std::vector<Deformation> out;
  auto it = doc.find("deformList");
  if (it == doc.end()) return out;
  if (!it->is_array()) json_error(path, "deformList", "expected an array");
  for (size_t i = 0; i < it->size(); ++i) {
    const json& d = (*it)[i];
    std::string where = "deformList[" + std::to_string(i) + "]";
    const json& type_value = json_require(d, "type", path, where);
    if (!type_value.is_string()) json_error(path, where + ", key 'type'", "expected \"x\", \"y\", \"z\" or \"rot2p\"");
    std::string type = type_value.get<std::string>();
    double initial = 0;
    if (auto v = d.find("initial"); v != d.end()) {
      initial = json_number(*v, path, where + ", key 'initial'");
    } else if (auto r = d.find("deformRange"); r != d.end()) {
      initial =
          range_initial[json_index(*r, range_initial.size(), path, where + ", key 'deformRange'", "deformRangeList")];
    } else {
      json_error(path, where, "missing key 'initial' (or 'deformRange' into deformRangeList)");
    }
    Deformation def;
    if (type == "x" || type == "y" || type == "z") {
      def.matrix = tcd_deformation_matrix(type, initial, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      def.description = "translation along " + type + " by " + fmt(initial) + " mm";
    } else if (type == "rot2p") {
      Eigen::Vector3d p1 = json_vec3(json_require(d, "point1", path, where), path, where + ", key 'point1'");
      Eigen::Vector3d p2 = json_vec3(json_require(d, "point2", path, where), path, where + ", key 'point2'");
      if ((p2 - p1).norm() == 0.0) json_error(path, where, "point1 and point2 coincide: no rotation axis");
      def.matrix = tcd_deformation_matrix(type, initial, p1, p2);
      def.description = "rotation by " + fmt(initial) + " deg about the axis " + fmt(p1) + " -> " + fmt(p2);
    } else {
      json_error(path, where + ", key 'type'", "expected \"x\", \"y\", \"z\" or \"rot2p\", found \"" + type + "\"");
    }
    out.push_back(def);
  }
  return out;
}

}  // namespace

Eigen::Matrix4d tcd_deformation_matrix(const std::string& type, double value, const Eigen::Vector3d& point1,
                                       const Eigen::Vector3d& point2) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  if (type == "x" || type == "y" || type == "z") {
    M(type[0] - 'x', 3) = value;
  } else if (type == "rot2p") {
    // Right-handed rotation about the axis through point1 in direction point2 - point1.
    Eigen::Vector3d axis = (point2 - point1).normalized();
    Eigen::Matrix3d R = Eigen::AngleAxisd(value * M_PI / 180.0, axis).toRotationMatrix();
    M.topLeftCorner<3, 3>() = R;
    M.topRightCorner<3, 1>() = point1 - R * point1;
  } else {
    throw std::invalid_argument("unknown .tcd deformation type " + type);
  }
  return M;
}

namespace {

// A sampled-grid element (type 3): "data" nested as [nx][ny][nz][3] (A per ampere, T*m/A; SimNIBS'
// ascii mode: its binary mode is a zlib-compressed Python pickle, which is never unpickled here)
// and "affine" (voxel -> coil frame, mm), deformed by M like SimNIBS' freeze_deformations.
std::shared_ptr<const SampledPotential> read_sampled_grid_element(const json& e, const Eigen::Matrix4d& M,
                                                                  const std::string& path, const std::string& where) {
  const json& data = json_require(e, "data", path, where);
  if (data.is_string())
    json_error(path, where + ", key 'data'",
               "a base64 string (SimNIBS' binary mode stores a Python pickle, which is not read: it can run code); "
               "save the coil with ascii_mode=True or as .nii.gz");
  const json& affine = json_require(e, "affine", path, where);
  Eigen::Matrix4d A;
  if (!affine.is_array() || affine.size() != 4) json_error(path, where + ", key 'affine'", "expected a 4 x 4 array");
  for (int r = 0; r < 4; ++r) {
    if (!affine[r].is_array() || affine[r].size() != 4)
      json_error(path, where + ", key 'affine'", "expected a 4 x 4 array");
    for (int c = 0; c < 4; ++c) {
      if (!affine[r][c].is_number()) json_error(path, where + ", key 'affine'", "expected numbers");
      A(r, c) = affine[r][c].get<double>();
    }
  }
  const Eigen::Matrix4d W = M * A;
  auto p = std::make_shared<SampledPotential>();
  p->spacing = grid_spacing_of_affine(W, path + " (" + where + ")");
  p->origin = W.topRightCorner<3, 1>();
  auto size_of = [&](const json& a, const std::string& what) {
    if (!a.is_array() || a.empty())
      json_error(path, where + ", key 'data'", "expected nested arrays [nx][ny][nz][3] (" + what + ")");
    return a.size();
  };
  const size_t nx = size_of(data, "x"), ny = size_of(data[0], "y"), nz = size_of(data[0][0], "z");
  if (double(nx) * double(ny) * double(nz) > double(limits::kMaxVoxels))
    json_error(path, where + ", key 'data'", "more than " + std::to_string(limits::kMaxVoxels) + " grid nodes");
  p->nx = int(nx);
  p->ny = int(ny);
  p->nz = int(nz);
  p->values.assign(4 * nx * ny * nz, 0.0f);
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  for (size_t i = 0; i < nx; ++i) {
    if (size_of(data[i], "y") != ny) json_error(path, where + ", key 'data'", "rows of unequal length");
    for (size_t j = 0; j < ny; ++j) {
      if (size_of(data[i][j], "z") != nz) json_error(path, where + ", key 'data'", "rows of unequal length");
      for (size_t k = 0; k < nz; ++k) {
        const json& v = data[i][j][k];
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
          json_error(path, where + ", key 'data'", "expected three numbers (Ax, Ay, Az) per grid node");
        const Eigen::Vector3d a = R * Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
        const size_t node = i + nx * (j + ny * k);
        for (int c = 0; c < 3; ++c) p->values[4 * node + c] = float(a[c]);
      }
    }
  }
  return p;
}

}  // namespace

Coil parse_tcd(const std::string& text, const std::string& path, const TcdOptions& options) {
  json doc = parse_json(text, path);
  if (!doc.is_object()) json_error(path, "", "expected a JSON object (a SimNIBS .tcd coil)");
  Coil coil;
  coil.name = file_name(path);
  if (auto n = doc.find("name"); n != doc.end() && n->is_string()) coil.name = n->get<std::string>();
  coil.source = "SimNIBS .tcd file " + file_name(path);
  if (auto b = doc.find("brand"); b != doc.end() && b->is_string()) coil.source += ", brand " + b->get<std::string>();

  const std::vector<Stimulator> stimulators = read_stimulators(doc, path);
  const std::vector<Deformation> deformations = read_deformations(doc, path);
  if (options.stimulator >= static_cast<int>(stimulators.size()))
    throw_input_error(path, 0,
                      "stimulator " + std::to_string(options.stimulator) + " requested, but stimulatorList has " +
                          std::to_string(stimulators.size()) + " entries");

  const json& list = json_require(doc, "coilElementList", path, "top level");
  if (!list.is_array() || list.empty())
    json_error(path, "coilElementList", "expected a non-empty array of coil elements");
  std::vector<int> used_stimulators;
  size_t line_elements = 0, zero_length = 0, skipped = 0;
  bool casing = doc.contains("coilModels") || doc.contains("coilCasing");
  for (size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    std::string where = "coilElementList[" + std::to_string(i) + "]";
    const json& type_value = json_require(e, "type", path, where);
    if (!type_value.is_number_integer())
      json_error(path, where + ", key 'type'", "expected 1 (dipoles) or 2 (line elements)");
    int type = type_value.get<int>();
    if (type != 1 && type != 2 && type != 3)
      json_error(path, where + ", key 'type'",
                 "expected 1 (dipoles), 2 (line elements) or 3 (sampled A grid), found " + std::to_string(type));
    int stimulator = -1;
    if (auto s = e.find("stimulator"); s != e.end() && !s->is_null())
      stimulator = json_index(*s, stimulators.size(), path, where + ", key 'stimulator'", "stimulatorList");
    if (options.stimulator >= 0 && stimulator != options.stimulator) {
      ++skipped;
      continue;
    }
    if (stimulator >= 0 &&
        std::find(used_stimulators.begin(), used_stimulators.end(), stimulator) == used_stimulators.end())
      used_stimulators.push_back(stimulator);
    if (e.contains("elementCasing")) casing = true;

    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    if (auto d = e.find("deformations"); d != e.end()) {
      if (!d->is_array())
        json_error(path, where + ", key 'deformations'", "expected an array of indices into deformList");
      for (const auto& k : *d) {
        int index = json_index(k, deformations.size(), path, where + ", key 'deformations'", "deformList");
        M = deformations[index].matrix * M;  // SimNIBS applies the listed deformations first to last
        coil.notes.push_back("deformList[" + std::to_string(index) + "] (" + deformations[index].description +
                             ") applied at its initial value to coilElementList[" + std::to_string(i) + "]");
      }
    }
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = M.topRightCorner<3, 1>();
    if (type == 3) {
      if (coil.potential) json_error(path, where, "a second sampled-grid element (type 3): one is read per coil");
      coil.potential = read_sampled_grid_element(e, M, path, where);
      continue;
    }
    // Coil elements are bounded in all (limits.h); 'values' has as many rows as 'points'.
    const size_t room = limits::kMaxCoilElements - std::min(limits::kMaxCoilElements, coil.element_count());
    auto points = read_array3(json_require(e, "points", path, where), path, where + ", key 'points'", room);
    auto values = read_array3(json_require(e, "values", path, where), path, where + ", key 'values'", points.size());
    if (points.size() != values.size())
      json_error(
          path, where,
          "'points' has " + std::to_string(points.size()) + " rows but 'values' has " + std::to_string(values.size()));
    for (size_t k = 0; k < points.size(); ++k) {
      Eigen::Vector3d p = R * points[k] + t, v = R * values[k];
      if (type == 1) {
        coil.dipoles.push_back({p, v});
      } else if (v.norm() == 0.0) {
        ++zero_length;
      } else {
        coil.segments.push_back({p - 0.5 * v, p + 0.5 * v, 1.0});
        ++line_elements;
      }
    }
  }
  if (coil.potential && coil.element_count() > 0)
    throw_input_error(path, 0, "a sampled-grid element (type 3) together with current elements is not supported");
  if (coil.element_count() == 0 && zero_length == 0 && !coil.potential)
    throw_input_error(path, 0, "no coil elements are driven by stimulator " + std::to_string(options.stimulator));

  if (line_elements)
    coil.notes.push_back(std::to_string(line_elements) +
                         " line elements (type 2, position p, vector v) read as straight segments p - v/2 -> p + v/2 "
                         "(SimNIBS sums them as point currents; see docs/coil-format.md)");
  if (zero_length)
    coil.notes.push_back(std::to_string(zero_length) + " line elements of zero length dropped (they carry no current)");
  if (casing) coil.notes.push_back("casing models (coilModels) ignored: they are geometry, not currents");
  if (options.stimulator >= 0) {
    const Stimulator& s = stimulators[options.stimulator];
    coil.didt_max = s.max_didt;
    coil.notes.push_back("only elements of stimulator " + std::to_string(options.stimulator) + " ('" + s.name +
                         "') read; " + std::to_string(skipped) + " element lists of other stimulators skipped");
  } else if (!used_stimulators.empty()) {
    std::optional<double> common = stimulators[used_stimulators[0]].max_didt;
    std::string list_text;
    for (int k : used_stimulators) {
      const Stimulator& s = stimulators[k];
      if (s.max_didt != common) common.reset();
      list_text += (list_text.empty() ? "" : "; ") + std::to_string(k) + " '" + s.name + "' maxdIdt " +
                   (s.max_didt ? fmt(*s.max_didt) + " A/s" : "unknown");
    }
    coil.didt_max = common;
    if (used_stimulators.size() > 1)
      coil.notes.push_back("elements of all " + std::to_string(used_stimulators.size()) +
                           " stimulators read and summed as if driven together (" + list_text +
                           "); select one with the stimulator option" +
                           (common ? "" : "; didt_max left unset because the stimulators differ"));
  }
  validate_coil(coil, path);
  return coil;
}

TcdOptions tcd_options(std::optional<int> stimulator, const std::string& what) {
  if (stimulator && *stimulator < 0) throw InputError(what + " must be >= 0 (an index into the .tcd stimulatorList)");
  return TcdOptions{stimulator.value_or(-1)};
}

Coil read_tcd(const std::string& path, const TcdOptions& options) {
  return parse_tcd(read_text_file(path), path, options);
}

}  // namespace cm::coil
