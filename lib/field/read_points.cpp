#include "field/read_points.h"

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/validate.h"

namespace cm::field {

PointMatrix read_points_csv(const std::string& path) {
  CsvTable t = read_csv(path);
  const int cx = t.require("x"), cy = t.require("y"), cz = t.require("z");
  require_coordinate_columns(t, {cx, cy, cz}, path);
  if (t.rows.empty()) throw_input_error(path, 0, "no points: expected rows of x,y,z after the header");
  PointMatrix p(t.rows.size(), 3);
  for (size_t i = 0; i < t.rows.size(); ++i) p.row(i) << t.rows[i][cx], t.rows[i][cy], t.rows[i][cz];
  return p;
}

}  // namespace cm::field
