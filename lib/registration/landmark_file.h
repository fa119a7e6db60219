#pragma once
// Point files of the registration: named point pairs in image and head-marker coordinates: the landmark file of
// `corticomap register` (lm.csv) and its target file. CSV with a header holding the columns
//   name,image_x,image_y,image_z,head_x,head_y,head_z      (mm; other columns are ignored)
// (read by core/csv_table.h). `name` is free text (in double quotes when it holds a comma); every
// other field must be a number.
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/point_matrix.h"

namespace cm::registration {

struct NamedPointPairs {
  std::vector<std::string> names;
  PointMatrix image;
  PointMatrix head;
};
CM_DESCRIBE(NamedPointPairs, "named points", (names), (image, "(N, 3) image coordinates, mm"),
            (head, "(N, 3) head-marker coordinates, mm"))

// Throws InputError naming file and line for a missing column, a bad number or a wrong field count.
NamedPointPairs read_named_point_pairs(const std::string& path);

// Digitised points: a CSV with columns x,y,z (mm; others ignored). Throws InputError naming the
// file when a column is missing, a value is bad, or there are no rows.
PointMatrix read_xyz_points(const std::string& path);

// Written through a temporary file (core/output_files.h).
void write_named_point_pairs(const std::string& path, const NamedPointPairs& pairs);

}  // namespace cm::registration
