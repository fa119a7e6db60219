#pragma once
// Calibration data: one robot pose per row, A_i = ^R T_E (robot base <- flange), B_i = ^T T_M
// (tracker <- coil-top marker), optionally C_i = ^T T_P (tracker <- probe at the coil's effective
// point); the notation of [Wang2018], Eq. 3. Translations in mm.
// CSV format (header required): A11,A12,A13,A14,A21,...,A34, B11...B34 [, C11...C34] -- the top
// three rows of each 4x4, row-major. Other columns are ignored.
#include <optional>
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"

namespace cm::calibration {

struct CalibrationData {
  std::vector<Pose> A, B, C;  // C empty when the file has no probe columns
  std::vector<long> lines;
  std::string path;

  size_t size() const { return A.size(); }
  bool has_probe() const { return !C.empty(); }
};
CM_DESCRIBE(CalibrationData, "a calibration set", (A, "(n, 4, 4) ^R T_E"), (B, "(n, 4, 4) ^T T_M"),
            (
                C, [](const CalibrationData& d) { return d.has_probe() ? std::optional(d.C) : std::nullopt; },
                "(n, 4, 4) ^T T_P, None without probe columns"),
            (lines, "1-based file line of each pose (0 when not from a file)"), (path, "for messages"))

// Reads the CSV format above; throws InputError naming file, line and column on bad input.
CalibrationData read_calibration_csv(const std::string& path);
// Writes A, B (and C when present) with 12 significant digits, atomically.
void write_calibration_csv(const std::string& path, const CalibrationData& data);

// Column names "A11".."A34" for prefix "A".
std::vector<std::string> pose_columns(const std::string& prefix);

// One human-readable warning per matrix family whose rotation part is not orthonormal within
// tolerance (max |R^T R - I| element, or det R < 0), naming the 1-based data rows and file lines.
std::vector<std::string> rigidity_warnings(const CalibrationData& data, double tolerance = 1e-3);

// Rows first..last (1-based, inclusive) parsed from "first:last" (or "k" for one row). Throws
// InputError when the text is malformed or the range leaves [1, size].
struct RowRange {
  size_t first = 1, last = 0;  // 1-based, inclusive
};
RowRange parse_row_range(const std::string& text, size_t size, const std::string& option);

// The poses of rows first..last (1-based, inclusive).
CalibrationData select_rows(const CalibrationData& data, RowRange range);

}  // namespace cm::calibration
