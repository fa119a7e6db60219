#include "navigator/brainsight_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "core/input_error.h"
#include "core/output_files.h"
#include "navigator/coil_axes.h"
#include "navigator/image_frames.h"
#include "navigator/pose_checks.h"

namespace cm::navigator {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

struct Table {
  std::string name;  // first column name, e.g. "Sample Name"
  std::vector<std::string> columns;
  long header_line = 0;
  std::vector<std::vector<std::string>> rows;
  std::vector<long> lines;
  int find(const std::string& c) const {
    for (size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == c) return static_cast<int>(k);
    return -1;
  }
};

const char* kPoseColumns[12] = {"Loc. X", "Loc. Y", "Loc. Z", "m0n0", "m0n1", "m0n2",
                                "m1n0",   "m1n1",   "m1n2",   "m2n0", "m2n1", "m2n2"};

bool is_null(const std::string& v) { return v == "(null)" || v.empty(); }

double number(const std::string& path, long line, const std::string& column, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size())
    throw_input_error(path, line, "column '" + column + "': '" + v + "' is not a number");
  return x;
}

// "HH:MM:SS.mmm" -> ms since midnight, NaN when absent or not of that form.
double time_of_day_ms(const std::string& t) {
  int h = 0, m = 0;
  double sec = 0;
  if (std::sscanf(t.c_str(), "%d:%d:%lf", &h, &m, &sec) != 3) return kMissing;
  return ((h * 60.0 + m) * 60.0 + sec) * 1000.0;
}

}  // namespace

NavigatorSession read_brainsight_text(const std::string& path, const BrainsightOptions& o) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open the file");
  NavigatorSession s;
  s.path = path;
  std::map<std::string, std::string> header;
  std::vector<Table> tables;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line.compare(0, 2, "# ") == 0) {
      const std::string body = line.substr(2);
      if (body.find('\t') != std::string::npos) {
        Table t;
        t.columns = split(body, '\t');
        t.name = t.columns[0];
        t.header_line = n;
        tables.push_back(t);
      } else if (tables.empty()) {
        const size_t colon = body.find(": ");
        if (colon != std::string::npos) header[body.substr(0, colon)] = body.substr(colon + 2);
      }
      continue;
    }
    if (line[0] == '#') continue;
    if (tables.empty())
      throw_input_error(path, n, "data before any '# <column>\\t...' table header (Brainsight export expected)");
    Table& t = tables.back();
    std::vector<std::string> f = split(line, '\t');
    if (f.size() != t.columns.size())
      throw_input_error(path, n,
                        "expected " + std::to_string(t.columns.size()) + " tab-separated fields (as the '# " + t.name +
                            "' header on line " + std::to_string(t.header_line) + "), found " +
                            std::to_string(f.size()));
    t.rows.push_back(f);
    t.lines.push_back(n);
  }
  const Table* table = nullptr;
  for (const auto& t : tables)
    if (t.name == "Sample Name" && !t.rows.empty()) table = &t;
  if (!table)
    for (const auto& t : tables)
      if (t.name == "Target Name" && !t.rows.empty()) table = &t;
  if (!table)
    throw_input_error(path, 0, "no '# Sample Name' or '# Target Name' table with rows (Brainsight export expected)");
  s.format = table->name == "Sample Name" ? "brainsight-samples" : "brainsight-targets";
  s.coordinate_space = header.count("Coordinate system") ? header["Coordinate system"] : "";
  Eigen::Matrix4d world_from_frame = Eigen::Matrix4d::Identity();
  if (s.coordinate_space == "NIfTI:Aligned" || s.coordinate_space == "NIfTI:Scanner") {
    s.frame = "nifti-world";
  } else if (s.coordinate_space == "Brainsight") {
    if (!o.t1)
      throw_input_error(path, 0, "'# Coordinate system: Brainsight' needs the T1 image (--t1 T1.nii.gz) to convert");
    world_from_frame = brainsight_from_world(*o.t1).inverse();
    s.frame = "brainsight";
  } else {
    throw_input_error(path, 0,
                      "'# Coordinate system: " + s.coordinate_space +
                          "': expected NIfTI:Aligned, NIfTI:Scanner or Brainsight (export from Brainsight in the "
                          "subject's NIfTI space)");
  }
  int idx[12];
  for (int k = 0; k < 12; ++k) {
    idx[k] = table->find(kPoseColumns[k]);
    if (idx[k] < 0)
      throw_input_error(path, table->header_line,
                        "'# " + table->name + "' table has no column '" + kPoseColumns[k] + "'");
  }
  std::vector<int> emg;
  for (int k = 1;; ++k) {
    const int c = table->find("EMG Peak-to-peak " + std::to_string(k));
    if (c < 0) break;
    emg.push_back(c);
    s.muscles.push_back("EMG" + std::to_string(k));
  }
  const int power = table->find("Stim. Power A"), time = table->find("Time");
  for (size_t r = 0; r < table->rows.size(); ++r) {
    const auto& f = table->rows[r];
    const long ln = table->lines[r];
    NavigatorPulse p;
    p.line = ln;
    p.name = f[0];
    int nulls = 0;
    for (int k = 0; k < 12; ++k) nulls += is_null(f[idx[k]]) ? 1 : 0;
    if (nulls == 12) {
      p.tracked = false;
    } else if (nulls > 0) {
      throw_input_error(path, ln, "the location and axes are partly '(null)': expected all 12 values or none");
    } else {
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      for (int k = 0; k < 3; ++k) T(k, 3) = number(path, ln, kPoseColumns[k], f[idx[k]]);
      for (int axis = 0; axis < 3; ++axis)
        for (int j = 0; j < 3; ++j)
          T(j, axis) = number(path, ln, kPoseColumns[3 + 3 * axis + j], f[idx[3 + 3 * axis + j]]);
      check_rigid(T, located(path, ln, "'" + p.name + "'"), o.tolerance);
      p.pose = brainsight_to_simnibs(world_from_frame * T);
    }
    if (power >= 0 && !is_null(f[power])) p.stimulator_output = number(path, ln, "Stim. Power A", f[power]);
    if (time >= 0) p.time_ms = time_of_day_ms(f[time]);
    for (size_t m = 0; m < emg.size(); ++m)
      p.responses.push_back(is_null(f[emg[m]]) ? kMissing : number(path, ln, s.muscles[m], f[emg[m]]));
    s.pulses.push_back(p);
  }
  warn_untracked(s, "samples", "'(null)' location");
  return s;
}

void write_brainsight_targets(const std::string& path, const std::vector<Eigen::Matrix4d>& poses,
                              const std::vector<std::string>& names) {
  if (!names.empty() && names.size() != poses.size())
    throw InputError("got " + std::to_string(names.size()) + " target names for " + std::to_string(poses.size()) +
                     " poses");
  std::ostringstream out;
  out << "# Version: 12\n# Coordinate system: NIfTI:Aligned\n# Created by: corticomap\n"
         "# Units: millimetres, degrees, milliseconds, and microvolts\n# Encoding: UTF-8\n"
         "# Notes: Each column is delimited by a tab. Each value within a column is delimited by a semicolon.\n"
         "# Target Name";
  for (const char* c : kPoseColumns) out << '\t' << c;
  out << '\n';
  for (size_t i = 0; i < poses.size(); ++i) {
    check_rigid(poses[i], "pose " + std::to_string(i + 1), 1e-6);
    const Eigen::Matrix4d B = simnibs_to_brainsight(poses[i]);
    const std::string name = names.empty() ? std::to_string(i + 1) : names[i];
    if (name.find('\t') != std::string::npos || name.find('\n') != std::string::npos)
      throw InputError("target name '" + name + "' contains a tab or line break");
    out << name;
    for (int k = 0; k < 3; ++k) out << '\t' << exact_number(B(k, 3));
    for (int axis = 0; axis < 3; ++axis)
      for (int j = 0; j < 3; ++j) out << '\t' << exact_number(B(j, axis));
    out << '\n';
  }
  write_output_text(path, out.str());
}

}  // namespace cm::navigator
