#include "core/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/output_files.h"

namespace cm {
namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

}  // namespace

int CsvTable::find(const std::string& name) const {
  for (size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) return static_cast<int>(j);
  return -1;
}

int CsvTable::require(const std::string& name) const {
  int j = find(name);
  if (j < 0) {
    std::string have;
    for (const auto& c : columns) have += (have.empty() ? "" : ",") + c;
    throw_input_error(path, 1, "missing column '" + name + "' (header has: " + have + ")");
  }
  return j;
}

std::vector<double> CsvTable::column(const std::string& name) const {
  int j = require(name);
  std::vector<double> v(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) v[i] = rows[i][j];
  return v;
}

const std::vector<std::string>& CsvTable::text_column(const std::string& name) const {
  require(name);
  for (size_t k = 0; k < text_columns.size(); ++k)
    if (text_columns[k] == name) return text[k];
  throw_input_error(path, 1, "column '" + name + "' was not read as text");
}

std::vector<CsvRecord> split_csv_records(const std::string& text, const std::string& path) {
  std::vector<CsvRecord> out;
  const size_t n = text.size();
  size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 byte-order mark
  long line = 1;
  auto blank = [&](size_t k) { return k < n && (text[k] == ' ' || text[k] == '\t'); };
  auto end_of_line = [&](size_t k) { return k >= n || text[k] == '\n' || text[k] == '\r'; };
  auto skip_line_end = [&]() {  // at \n, \r\n or a lone \r
    if (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n') ++i;
    ++i;
    ++line;
  };
  while (i < n) {
    size_t j = i;
    while (blank(j)) ++j;
    if (end_of_line(j)) {  // empty line
      i = j;
      if (i < n) skip_line_end();
      continue;
    }
    if (text[j] == '#') {  // comment line
      i = j;
      while (!end_of_line(i)) ++i;
      if (i < n) skip_line_end();
      continue;
    }
    CsvRecord r;
    r.line = line;
    for (;;) {
      while (blank(i)) ++i;
      std::string f;
      if (i < n && text[i] == '"') {
        const long opened = line;
        ++i;
        for (;;) {
          if (i >= n) throw_input_error(path, opened, "unterminated quoted field (a '\"' without its closing '\"')");
          const char c = text[i++];
          if (c == '"') {
            if (i < n && text[i] == '"') {
              f += '"';
              ++i;
              continue;
            }
            break;
          }
          if (c == '\n' || (c == '\r' && !(i < n && text[i] == '\n'))) ++line;
          f += c;
        }
        while (blank(i)) ++i;
        if (i < n && text[i] != ',' && !end_of_line(i))
          throw_input_error(path, line,
                            "unexpected '" + std::string(1, text[i]) +
                                "' after a closing quote (a quoted field ends at '\"' followed by ',' "
                                "or the line end; write a quote inside quotes as \"\")");
      } else {
        const size_t b = i;
        while (i < n && text[i] != ',' && !end_of_line(i)) ++i;
        f = trim(text.substr(b, i - b));
      }
      r.fields.push_back(std::move(f));
      if (i < n && text[i] == ',') {
        ++i;
        continue;
      }
      if (i < n) skip_line_end();
      break;
    }
    out.push_back(std::move(r));
  }
  return out;
}

CsvTable parse_csv(const std::string& text, const std::string& path, bool allow_non_finite,
                   const std::vector<std::string>& text_columns) {
  CsvTable t;
  t.path = path;
  const std::vector<CsvRecord> records = split_csv_records(text, path);
  if (records.empty()) throw_input_error(path, 0, "empty file: expected a header line");
  const CsvRecord& header = records[0];
  t.columns = header.fields;
  for (size_t j = 0; j < t.columns.size(); ++j) {
    if (t.columns[j].empty())
      throw_input_error(path, header.line, "empty column name in header (column " + std::to_string(j + 1) + ")");
    for (size_t k = 0; k < j; ++k)
      if (t.columns[k] == t.columns[j])
        throw_input_error(path, header.line,
                          "duplicated column name '" + t.columns[j] + "' (columns " + std::to_string(k + 1) + " and " +
                              std::to_string(j + 1) + "): each column needs its own name");
  }
  std::vector<int> text_index(t.columns.size(), -1);
  for (const auto& name : text_columns) {
    const int j = t.find(name);
    if (j < 0) continue;
    text_index[size_t(j)] = int(t.text_columns.size());
    t.text_columns.push_back(name);
  }
  t.text.resize(t.text_columns.size());
  for (size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& rec = records[r];
    const auto& fields = rec.fields;
    if (fields.size() != t.columns.size())
      throw_input_error(path, rec.line,
                        "expected " + std::to_string(t.columns.size()) + " comma-separated values, found " +
                            std::to_string(fields.size()));
    std::vector<double> row(fields.size());
    for (size_t j = 0; j < fields.size(); ++j) {
      const std::string& f = fields[j];
      if (text_index[j] >= 0) {
        t.text[size_t(text_index[j])].push_back(f);
        row[j] = std::nan("");
        continue;
      }
      char* end = nullptr;
      errno = 0;
      double v = f.empty() ? 0.0 : std::strtod(f.c_str(), &end);
      if (f.empty() || end != f.c_str() + f.size())
        throw_input_error(path, rec.line, "column '" + t.columns[j] + "': expected a number, found '" + f + "'");
      if (!allow_non_finite && !std::isfinite(v))
        throw_input_error(path, rec.line, "column '" + t.columns[j] + "': value is not finite ('" + f + "')");
      row[j] = v;
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(rec.line);
  }
  return t;
}

CsvTable read_csv(const std::string& path, bool allow_non_finite, const std::vector<std::string>& text_columns) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path, 0, "cannot open file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_csv(ss.str(), path, allow_non_finite, text_columns);
}

std::string csv_field(const std::string& text) {
  const bool plain =
      text.find_first_of(",\"\r\n") == std::string::npos &&
      (text.empty() || (text.front() != ' ' && text.front() != '\t' && text.back() != ' ' && text.back() != '\t'));
  if (plain) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_csv(const std::string& path, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows, int precision) {
  std::ostringstream out;
  out.precision(precision);
  for (size_t j = 0; j < columns.size(); ++j) out << (j ? "," : "") << csv_field(columns[j]);
  out << "\n";
  for (const auto& r : rows) {
    for (size_t j = 0; j < r.size(); ++j) out << (j ? "," : "") << r[j];
    out << "\n";
  }
  write_output_text(path, out.str());
}

}  // namespace cm
