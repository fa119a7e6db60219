#include "coil/coil_json.h"

#include <set>
#include <sstream>

#include "coil/json_fields.h"
#include "core/input_error.h"
#include "core/output_files.h"

namespace cm::coil {
namespace {

using nlohmann::json;

std::string file_stem(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

void check_keys(const json& obj, const std::set<std::string>& allowed, const std::string& path,
                const std::string& where) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (allowed.count(it.key())) continue;
    std::string list;
    for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
    json_error(path, where, "unknown key '" + it.key() + "' (expected one of: " + list + ")");
  }
}

double optional_weight(const json& e, const std::string& path, const std::string& where) {
  auto it = e.find("weight");
  return it == e.end() ? 1.0 : json_number(*it, path, where + ", key 'weight'");
}

void read_element(const json& e, size_t index, const std::string& path, Coil& coil) {
  std::string where = "element " + std::to_string(index);
  if (!e.is_object()) json_error(path, where, "expected a JSON object with a \"type\"");
  const json& type_value = json_require(e, "type", path, where);
  if (!type_value.is_string()) json_error(path, where, "key 'type' must be a string");
  std::string type = type_value.get<std::string>();
  where += " (" + type + ")";
  auto key = [&](const char* k) { return where + ", key '" + k + "'"; };

  if (type == "polyline") {
    check_keys(e, {"type", "points", "closed", "weight"}, path, where);
    const json& pts = json_require(e, "points", path, where);
    if (!pts.is_array() || pts.size() < 2)
      json_error(path, key("points"), "expected an array of at least 2 [x, y, z] points");
    bool closed = false;
    if (auto it = e.find("closed"); it != e.end()) {
      if (!it->is_boolean()) json_error(path, key("closed"), "expected true or false");
      closed = it->get<bool>();
    }
    double w = optional_weight(e, path, where);
    std::vector<Eigen::Vector3d> p;
    for (size_t i = 0; i < pts.size(); ++i)
      p.push_back(json_vec3(pts[i], path, key("points") + ", point " + std::to_string(i)));
    for (size_t i = 0; i + 1 < p.size(); ++i) coil.segments.push_back({p[i], p[i + 1], w});
    if (closed) coil.segments.push_back({p.back(), p.front(), w});
  } else if (type == "segment") {
    check_keys(e, {"type", "a", "b", "weight"}, path, where);
    Segment s;
    s.a = json_vec3(json_require(e, "a", path, where), path, key("a"));
    s.b = json_vec3(json_require(e, "b", path, where), path, key("b"));
    s.weight = optional_weight(e, path, where);
    coil.segments.push_back(s);
  } else if (type == "ring") {
    check_keys(e, {"type", "centre", "normal", "radius", "weight"}, path, where);
    Ring r;
    r.centre = json_vec3(json_require(e, "centre", path, where), path, key("centre"));
    Eigen::Vector3d n = json_vec3(json_require(e, "normal", path, where), path, key("normal"));
    if (n.norm() == 0.0) json_error(path, key("normal"), "expected a non-zero vector");
    r.normal = n.normalized();
    r.radius = json_number(json_require(e, "radius", path, where), path, key("radius"));
    if (!(r.radius > 0.0)) json_error(path, key("radius"), "expected a positive radius (mm)");
    r.weight = optional_weight(e, path, where);
    coil.rings.push_back(r);
  } else if (type == "dipole") {
    check_keys(e, {"type", "position", "moment"}, path, where);
    Dipole d;
    d.position = json_vec3(json_require(e, "position", path, where), path, key("position"));
    d.moment = json_vec3(json_require(e, "moment", path, where), path, key("moment"));
    coil.dipoles.push_back(d);
  } else {
    json_error(path, where, "unknown element type (expected polyline, segment, ring or dipole)");
  }
}

std::string num(double v) { return json(v).dump(); }

std::string vec(const Eigen::Vector3d& p) { return "[" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + "]"; }

}  // namespace

Coil parse_coil_json(const std::string& text, const std::string& path) {
  json doc = parse_json(text, path);
  if (!doc.is_object()) json_error(path, "", "expected a JSON object (a corticomap coil file)");
  check_keys(doc, {"format", "version", "name", "source", "didt_max", "notes", "elements"}, path, "top level");
  const json& format = json_require(doc, "format", path, "top level");
  if (format != "corticomap-coil")
    json_error(path, "key 'format'", "expected \"corticomap-coil\", found " + format.dump().substr(0, 40));
  const json& version = json_require(doc, "version", path, "top level");
  if (version != 1) json_error(path, "key 'version'", "expected 1 (the only version), found " + version.dump());

  Coil coil;
  coil.name = file_stem(path);
  if (auto it = doc.find("name"); it != doc.end()) {
    if (!it->is_string()) json_error(path, "key 'name'", "expected a string");
    coil.name = it->get<std::string>();
  }
  if (auto it = doc.find("source"); it != doc.end()) {
    if (!it->is_string()) json_error(path, "key 'source'", "expected a string");
    coil.source = it->get<std::string>();
  }
  if (auto it = doc.find("didt_max"); it != doc.end()) {
    double d = json_number(*it, path, "key 'didt_max'");
    if (!(d > 0.0)) json_error(path, "key 'didt_max'", "expected a positive dI/dt in A/s");
    coil.didt_max = d;
  }
  if (auto it = doc.find("notes"); it != doc.end()) {
    if (!it->is_array()) json_error(path, "key 'notes'", "expected an array of strings");
    for (const auto& n : *it) {
      if (!n.is_string()) json_error(path, "key 'notes'", "expected an array of strings");
      coil.notes.push_back(n.get<std::string>());
    }
  }
  const json& elements = json_require(doc, "elements", path, "top level");
  if (!elements.is_array()) json_error(path, "key 'elements'", "expected an array of elements");
  for (size_t i = 0; i < elements.size(); ++i) read_element(elements[i], i, path, coil);
  validate_coil(coil, path);
  return coil;
}

Coil read_coil_json(const std::string& path) { return parse_coil_json(read_text_file(path), path); }

std::string coil_json_text(const Coil& coil) {
  std::vector<std::string> elements;
  const auto& s = coil.segments;
  for (size_t i = 0; i < s.size();) {
    size_t j = i + 1;
    while (j < s.size() && s[j].a == s[j - 1].b && s[j].weight == s[i].weight) ++j;
    std::ostringstream e;
    if (j - i == 1) {
      e << "{\"type\": \"segment\", \"a\": " << vec(s[i].a) << ", \"b\": " << vec(s[i].b)
        << ", \"weight\": " << num(s[i].weight) << "}";
    } else {
      bool closed = j - i >= 3 && s[j - 1].b == s[i].a;
      std::vector<Eigen::Vector3d> points;
      for (size_t k = i; k < j; ++k) points.push_back(s[k].a);
      if (!closed) points.push_back(s[j - 1].b);
      e << "{\"type\": \"polyline\", \"closed\": " << (closed ? "true" : "false")
        << ", \"weight\": " << num(s[i].weight) << ", \"points\": [";
      for (size_t k = 0; k < points.size(); ++k) e << (k ? ",\n      " : "\n      ") << vec(points[k]);
      e << "\n    ]}";
    }
    elements.push_back(e.str());
    i = j;
  }
  for (const auto& r : coil.rings)
    elements.push_back("{\"type\": \"ring\", \"centre\": " + vec(r.centre) + ", \"normal\": " + vec(r.normal) +
                       ", \"radius\": " + num(r.radius) + ", \"weight\": " + num(r.weight) + "}");
  for (const auto& d : coil.dipoles)
    elements.push_back("{\"type\": \"dipole\", \"position\": " + vec(d.position) + ", \"moment\": " + vec(d.moment) +
                       "}");

  std::ostringstream out;
  out << "{\n  \"format\": \"corticomap-coil\",\n  \"version\": 1,\n";
  out << "  \"name\": " << json(coil.name).dump() << ",\n";
  out << "  \"source\": " << json(coil.source).dump() << ",\n";
  if (coil.didt_max) out << "  \"didt_max\": " << num(*coil.didt_max) << ",\n";
  if (!coil.notes.empty()) out << "  \"notes\": " << json(coil.notes).dump() << ",\n";
  out << "  \"elements\": [";
  for (size_t i = 0; i < elements.size(); ++i) out << (i ? ",\n    " : "\n    ") << elements[i];
  out << (elements.empty() ? "]\n}\n" : "\n  ]\n}\n");
  return out.str();
}

void write_coil_json(const std::string& path, const Coil& coil) { write_output_text(path, coil_json_text(coil)); }

}  // namespace cm::coil
