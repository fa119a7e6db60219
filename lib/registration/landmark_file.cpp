#include "registration/landmark_file.h"

#include <sstream>

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "core/validate.h"

namespace cm::registration {

NamedPointPairs read_named_point_pairs(const std::string& path) {
  const CsvTable table = read_csv(path, false, {"name"});
  const char* cols[6] = {"image_x", "image_y", "image_z", "head_x", "head_y", "head_z"};
  int idx[6];
  for (int k = 0; k < 6; ++k) idx[k] = table.require(cols[k]);
  require_coordinate_columns(table, std::vector<int>(idx, idx + 6), path);
  const bool named = table.find("name") >= 0;
  NamedPointPairs p;
  const Eigen::Index n = Eigen::Index(table.rows.size());
  p.image.resize(n, 3);
  p.head.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      p.image(i, k) = table.rows[size_t(i)][size_t(idx[k])];
      p.head(i, k) = table.rows[size_t(i)][size_t(idx[k + 3])];
    }
    p.names.push_back(named ? table.text_column("name")[size_t(i)] : std::to_string(i + 1));
  }
  return p;
}

PointMatrix read_xyz_points(const std::string& path) {
  const CsvTable t = read_csv(path);
  const int x = t.require("x"), y = t.require("y"), z = t.require("z");
  require_coordinate_columns(t, {x, y, z}, path);
  PointMatrix p(Eigen::Index(t.rows.size()), 3);
  for (size_t i = 0; i < t.rows.size(); ++i)
    p.row(Eigen::Index(i)) << t.rows[i][size_t(x)], t.rows[i][size_t(y)], t.rows[i][size_t(z)];
  if (p.rows() == 0) throw_input_error(path, 0, "no points: expected rows of x,y,z (mm)");
  return p;
}

void write_named_point_pairs(const std::string& path, const NamedPointPairs& p) {
  std::ostringstream out;
  out.precision(10);
  out << "name,image_x,image_y,image_z,head_x,head_y,head_z\n";
  for (Eigen::Index i = 0; i < p.image.rows(); ++i)
    out << csv_field(p.names[size_t(i)]) << ',' << p.image(i, 0) << ',' << p.image(i, 1) << ',' << p.image(i, 2) << ','
        << p.head(i, 0) << ',' << p.head(i, 1) << ',' << p.head(i, 2) << '\n';
  write_output_text(path, out.str());
}

}  // namespace cm::registration
