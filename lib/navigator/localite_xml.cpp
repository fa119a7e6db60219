#include "navigator/localite_xml.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "coil/json_fields.h"
#include "core/enum_names.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "navigator/coil_axes.h"
#include "navigator/image_frames.h"
#include "navigator/pose_checks.h"

namespace cm::navigator {

namespace {
const EnumNames<LocaliteFrame> kLocaliteFrames = {{LocaliteFrame::Auto, "auto"},
                                                  {LocaliteFrame::Ras, "ras"},
                                                  {LocaliteFrame::Lps, "lps"},
                                                  {LocaliteFrame::Image, "image"}};
}  // namespace

std::string localite_frame_name(LocaliteFrame f) { return enum_name(kLocaliteFrames, f); }
LocaliteFrame parse_localite_frame(const std::string& name) {
  return parse_enum(kLocaliteFrames, name, "--localite-frame");
}

namespace {

long line_at(const std::string& text, ptrdiff_t offset) {
  if (offset < 0) return 0;
  const size_t end = std::min(text.size(), static_cast<size_t>(offset));
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<ptrdiff_t>(end), '\n'));
}

bool parse_double(const char* s, double& v) {
  if (!s || !*s) return false;
  char* end = nullptr;
  v = std::strtod(s, &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  return end && *end == '\0' && end != s;
}

}  // namespace

NavigatorSession read_localite_xml(const std::string& path, const LocaliteOptions& o) {
  const std::string text = coil::read_text_file(path);
  pugi::xml_document doc;
  const pugi::xml_parse_result res =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!res)
    throw_input_error(path, line_at(text, res.offset),
                      std::string("malformed XML: ") + res.description() +
                          " (Localite TriggerMarkers/InstrumentMarkers file expected)");
  const pugi::xml_node root = doc.document_element();
  const std::string root_name = root.name();
  NavigatorSession s;
  s.path = path;
  std::string marker;
  if (root_name == "TriggerMarkerList") {
    s.format = "localite-trigger-markers";
    marker = "TriggerMarker";
  } else if (root_name == "InstrumentMarkerList") {
    s.format = "localite-instrument-markers";
    marker = "InstrumentMarker";
  } else {
    throw_input_error(
        path, line_at(text, root.offset_debug()),
        "root element <" + root_name + ">: expected <TriggerMarkerList> or <InstrumentMarkerList> (Localite)");
  }
  s.coordinate_space = root.attribute("coordinateSpace").as_string();
  LocaliteFrame frame = o.frame;
  if (frame == LocaliteFrame::Auto) {
    std::string cs = s.coordinate_space;
    std::transform(cs.begin(), cs.end(), cs.begin(), ::toupper);
    if (cs == "RAS")
      frame = LocaliteFrame::Ras;
    else if (cs == "LPS")
      frame = LocaliteFrame::Lps;
    else
      throw_input_error(path, line_at(text, root.offset_debug()),
                        "<" + root_name + "> coordinateSpace=\"" + s.coordinate_space +
                            "\": expected RAS or LPS; for files without it give --localite-frame image --t1 T1.nii.gz "
                            "(Localite's image frame) or ras/lps");
  }
  Eigen::Matrix4d world_from_frame = Eigen::Matrix4d::Identity();
  if (frame == LocaliteFrame::Image) {
    if (!o.t1) throw InputError(located(path, 0, "--localite-frame image needs the T1 image (--t1 T1.nii.gz)"));
    world_from_frame = localite_image_from_world(*o.t1).inverse();
  }
  s.frame = localite_frame_name(frame);

  // An error at the line of node, prefix + detail (the line is found only then: line_at scans the text).
  auto error_at = [&](const pugi::xml_node& node, const std::string& prefix, const std::string& detail) {
    return InputError(located(path, line_at(text, node.offset_debug()), prefix + detail));
  };
  size_t index = 0;
  for (pugi::xml_node m = root.child(marker.c_str()); m; m = m.next_sibling(marker.c_str())) {
    ++index;
    const long line = line_at(text, m.offset_debug());
    const std::string where = located(path, line, "<" + marker + "> " + std::to_string(index));
    NavigatorPulse p;
    p.line = line;
    pugi::xml_node holder = m;
    if (marker == "InstrumentMarker") {
      holder = m.child("Marker");
      if (!holder) throw InputError(where + ": no <Marker> element");
      p.name = holder.attribute("description").as_string();
    } else {
      p.name = m.attribute("description").as_string();
      const pugi::xml_attribute t = m.attribute("recordingTime");
      if (t && !parse_double(t.value(), p.time_ms))
        throw InputError(where + ": recordingTime=\"" + t.value() + "\" is not a number of ms");
      if (!t) p.time_ms = kMissing;
      for (pugi::xml_node v = m.child("ResponseValues").child("Value"); v; v = v.next_sibling("Value")) {
        const std::string key = v.attribute("key").as_string(), value = v.attribute("response").as_string();
        if (key != "valueA" && key != "amplitudeA") continue;
        double x;
        if (value == "NaN" || value.empty())
          x = kMissing;
        else if (!parse_double(value.c_str(), x))
          throw error_at(v, "<Value key=\"" + key + "\"> ", "response=\"" + value + "\" is not a number");
        if (key == "valueA")
          p.didt = (std::isfinite(x) && x > 0) ? x * 1e6 : kMissing;  // A/us -> A/s; 0 = not recorded
        else
          p.stimulator_output = x;
      }
    }
    const pugi::xml_node mat = holder.child("Matrix4D");
    if (!mat) throw InputError(where + ": no <Matrix4D> element (the coil pose)");
    const std::string matrix = "<Matrix4D> of <" + marker + "> " + std::to_string(index) + ": ";
    Eigen::Matrix4d T;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        const std::string name = "data" + std::to_string(r) + std::to_string(c);
        const pugi::xml_attribute a = mat.attribute(name.c_str());
        if (!a) throw error_at(mat, matrix, "missing attribute " + name + " (expected data00 ... data33)");
        if (!parse_double(a.value(), T(r, c)))
          throw error_at(mat, matrix, name + "=\"" + a.value() + "\" is not a number");
      }
    if (T == Eigen::Matrix4d::Identity()) {
      p.tracked = false;  // Localite writes the identity when the coil was not tracked
    } else {
      check_rigid(
          T,
          located(path, line_at(text, mat.offset_debug()), "<Matrix4D> of <" + marker + "> " + std::to_string(index)),
          o.tolerance);
      Eigen::Matrix4d W = frame == LocaliteFrame::Lps ? lps_ras_flip(T) : world_from_frame * T;
      p.pose = localite_to_simnibs(W);
    }
    s.pulses.push_back(p);
  }
  if (s.pulses.empty())
    throw_input_error(path, line_at(text, root.offset_debug()), "<" + root_name + "> has no <" + marker + "> element");
  warn_untracked(s, "markers", "identity Matrix4D");
  return s;
}

void write_localite_instrument_markers(const std::string& path, const std::vector<Eigen::Matrix4d>& poses,
                                       const std::vector<std::string>& names, const std::string& coordinate_space) {
  if (coordinate_space != "RAS" && coordinate_space != "LPS")
    throw InputError("Localite coordinateSpace: expected RAS or LPS, got '" + coordinate_space + "'");
  if (!names.empty() && names.size() != poses.size())
    throw InputError("got " + std::to_string(names.size()) + " marker names for " + std::to_string(poses.size()) +
                     " poses");
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("InstrumentMarkerList");
  root.append_attribute("coordinateSpace") = coordinate_space.c_str();
  root.append_child(pugi::node_comment).set_value("This InstrumentMarkerList was written by corticomap");
  for (size_t i = 0; i < poses.size(); ++i) {
    check_rigid(poses[i], "pose " + std::to_string(i + 1), 1e-6);
    Eigen::Matrix4d L = simnibs_to_localite(poses[i]);
    if (coordinate_space == "LPS") L = lps_ras_flip(L);
    pugi::xml_node im = root.append_child("InstrumentMarker");
    im.append_attribute("alwaysVisible") = "false";
    im.append_attribute("index") = static_cast<unsigned long long>(i);
    im.append_attribute("selected") = "false";
    pugi::xml_node mk = im.append_child("Marker");
    mk.append_attribute("additionalInformation") = "";
    mk.append_attribute("color") = "#ff0000";
    mk.append_attribute("description") = (names.empty() ? std::to_string(i + 1) : names[i]).c_str();
    mk.append_attribute("set") = "true";
    pugi::xml_node mat = mk.append_child("Matrix4D");
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        mat.append_attribute(("data" + std::to_string(r) + std::to_string(c)).c_str()) =
            exact_number(r == 3 ? (c == 3 ? 1.0 : 0.0) : L(r, c)).c_str();
  }
  std::ostringstream out;
  doc.save(out, "    ", pugi::format_default, pugi::encoding_utf8);
  write_output_text(path, out.str());
}

}  // namespace cm::navigator
