#include "coil/coil_ccd.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>

#include "coil/json_fields.h"
#include "core/input_error.h"
#include "core/output_files.h"

namespace cm::coil {
namespace {

std::string trim(const std::string& s, const char* ws = " \t\r\n") {
  size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

std::string file_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string stem(const std::string& path) {
  std::string base = file_name(path);
  size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

}  // namespace

std::map<std::string, std::string> ccd_header_fields(const std::string& header_line) {
  // A key is an identifier ([A-Za-z_][A-Za-z0-9_]*) before "=" (spaces allowed between); a value
  // runs to the next key (so "x=-300,300" keeps its comma), minus trailing separators. Scanned by
  // hand: std::regex recurses once per character and overflowed the stack on a long header
  // (found by fuzzing, docs/reliability.md).
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  struct Key {
    size_t begin, end, value;  // name [begin, end), value starts after the '=' at value - 1
  };
  std::vector<Key> keys;
  for (size_t eq = header_line.find('='); eq != std::string::npos; eq = header_line.find('=', eq + 1)) {
    size_t end = eq;
    while (end > 0 && std::isspace(static_cast<unsigned char>(header_line[end - 1]))) --end;
    size_t begin = end;
    while (begin > 0 && ident(header_line[begin - 1])) --begin;
    while (begin < end && std::isdigit(static_cast<unsigned char>(header_line[begin]))) ++begin;
    if (begin < end) keys.push_back({begin, end, eq + 1});
  }
  std::map<std::string, std::string> out;
  for (size_t i = 0; i < keys.size(); ++i) {
    const size_t end = i + 1 < keys.size() ? keys[i + 1].begin : header_line.size();
    out[header_line.substr(keys[i].begin, keys[i].end - keys[i].begin)] =
        trim(header_line.substr(keys[i].value, end - keys[i].value), " \t\r\n;,");
  }
  return out;
}

Coil parse_ccd(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  long lineno = 0;
  auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++lineno;
    return true;
  };
  if (!next_line()) throw_input_error(path, 1, "empty file: expected a .ccd header line");
  Coil coil;
  coil.name = stem(path);
  coil.source = "SimNIBS .ccd file " + file_name(path);
  auto fields = ccd_header_fields(line);
  for (const auto& [key, value] : fields) {
    std::string lower = key;
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "didtmax") {
      double d = 0;
      if (!parse_double(value, d) || d <= 0)
        throw_input_error(path, 1, "header dIdtmax: expected a positive number in A/us, found '" + value + "'");
      coil.didt_max = d * 1e6;
    } else if (lower == "coilname" && !value.empty()) {
      coil.name = value;
    } else {
      std::string note = ".ccd header " + key;
      note.append("=").append(value);
      coil.notes.push_back(std::move(note));
    }
  }

  if (!next_line()) throw_input_error(path, 2, "expected the number of dipoles on line 2");
  std::string count_text = trim(line);
  char* end = nullptr;
  long count = std::strtol(count_text.c_str(), &end, 10);
  if (count_text.empty() || end != count_text.c_str() + count_text.size() || count < 0)
    throw_input_error(path, 2, "expected the number of dipoles (a non-negative integer), found '" + count_text + "'");

  while (next_line()) {
    std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    std::istringstream row(s);
    std::vector<std::string> tokens;
    for (std::string t; row >> t;) tokens.push_back(t);
    if (tokens.size() != 6)
      throw_input_error(
          path, lineno,
          "expected 6 numbers 'x y z mx my mz' (m, A*m^2), found " + std::to_string(tokens.size()) + " fields");
    double v[6];
    for (int j = 0; j < 6; ++j)
      if (!parse_double(tokens[j], v[j]))
        throw_input_error(path, lineno,
                          "field " + std::to_string(j + 1) + ": expected a finite number, found '" + tokens[j] + "'");
    coil.dipoles.push_back({Eigen::Vector3d(v[0], v[1], v[2]) * 1e3, Eigen::Vector3d(v[3], v[4], v[5])});
  }
  if (static_cast<long>(coil.dipoles.size()) != count)
    throw_input_error(path, 2,
                      "line 2 announces " + std::to_string(count) + " dipoles but the file has " +
                          std::to_string(coil.dipoles.size()) + " rows");
  validate_coil(coil, path);
  return coil;
}

Coil read_ccd(const std::string& path) { return parse_ccd(read_text_file(path), path); }

std::string ccd_text(const Coil& coil, const std::string& path) {
  if (!coil.segments.empty() || !coil.rings.empty())
    throw_input_error(path, 0,
                      "a .ccd file holds dipoles only; this coil has " + std::to_string(coil.segments.size()) +
                          " segments and " + std::to_string(coil.rings.size()) + " rings (write .json instead)");
  std::ostringstream out;
  out << "# " << file_name(path) << " version 1.0; written by corticomap; coilname=" << coil.name;
  if (coil.didt_max) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", *coil.didt_max / 1e6);
    out << "; dIdtmax=" << buf;
  }
  out << "\n" << coil.dipoles.size() << "\n# centers and weighted directions of the elements (magnetic dipoles)\n";
  char buf[256];
  for (const auto& d : coil.dipoles) {
    const Eigen::Vector3d p = d.position * 1e-3;
    std::snprintf(buf, sizeof buf, "%.17e %.17e %.17e %.17e %.17e %.17e\n", p.x(), p.y(), p.z(), d.moment.x(),
                  d.moment.y(), d.moment.z());
    out << buf;
  }
  return out.str();
}

void write_ccd(const std::string& path, const Coil& coil) { write_output_text(path, ccd_text(coil, path)); }

}  // namespace cm::coil
