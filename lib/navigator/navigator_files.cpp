#include "navigator/navigator_files.h"

#include <cctype>
#include <fstream>
#include <memory>

#include "core/input_error.h"

namespace cm::navigator {

NavigatorSession read_navigator(const std::string& path, const NavigatorImportOptions& o) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open the navigator file");
  std::string head(64, '\0');
  in.read(&head[0], 64);
  head.resize(static_cast<size_t>(in.gcount()));
  size_t k = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (k < head.size() && std::isspace(static_cast<unsigned char>(head[k]))) ++k;
  std::unique_ptr<io::NiftiGrid> t1;
  if (!o.t1.empty()) t1 = std::make_unique<io::NiftiGrid>(io::read_nifti_grid(o.t1));
  if (k < head.size() && head[k] == '<') {
    LocaliteOptions lo;
    lo.frame = o.localite_frame;
    lo.t1 = t1.get();
    lo.tolerance = o.tolerance;
    return read_localite_xml(path, lo);
  }
  if (head.compare(k, 2, "# ") == 0) {
    BrainsightOptions bo;
    bo.t1 = t1.get();
    bo.tolerance = o.tolerance;
    return read_brainsight_text(path, bo);
  }
  throw_input_error(path, 1,
                    "not a navigator export: expected Localite XML (TriggerMarkers/InstrumentMarkers) or "
                    "Brainsight text ('# Version: ...' header lines)");
}

std::string navigator_format_name(NavigatorFormat f) {
  return f == NavigatorFormat::Localite ? "localite" : "brainsight";
}

NavigatorFormat parse_navigator_format(const std::string& name) {
  if (name == "localite") return NavigatorFormat::Localite;
  if (name == "brainsight") return NavigatorFormat::Brainsight;
  throw InputError("--format: expected localite or brainsight, got '" + name + "'");
}

void write_navigator_targets(const std::string& path, NavigatorFormat format, const std::vector<Eigen::Matrix4d>& poses,
                             const std::vector<std::string>& names) {
  if (poses.empty()) throw InputError("no poses to export");
  if (format == NavigatorFormat::Localite)
    write_localite_instrument_markers(path, poses, names, "RAS");
  else
    write_brainsight_targets(path, poses, names);
}

}  // namespace cm::navigator
