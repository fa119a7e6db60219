// corticomap.navigator <-> lib/navigator: navigator exports in (Localite XML, Brainsight text) and
// targets out (docs/formats.md).
#include "convert.h"
#include "io/nifti_grid.h"
#include "navigator/image_frames.h"
#include "navigator/navigator_files.h"

namespace cm::py_bindings {
namespace {
using namespace cm::navigator;
using NS = NavigatorSession;
using TR = TrackedRecords;

}  // namespace

void bind_navigator(py::module_& m) {
  auto nv = m.def_submodule(
      "navigator",
      "Navigator exports in and targets out (lib/navigator; docs/formats.md): read() converts Localite "
      "TriggerMarkers/InstrumentMarkers XML or Brainsight text to world RAS mm and SimNIBS coil axes (+z into the "
      "head, +y handle; untracked pulses stay, flagged), records() gives the mappable pulses, write_targets() "
      "writes poses for a navigator.");
  bind_result<NavigatorSession>(nv).def("__len__", [](const NS& s) { return s.pulses.size(); });
  bind_result<TrackedRecords>(nv).def(
      "write_stimuli",
      [](const TR& t, const std::string& path) { mapping::write_stimulation_records(path, t.records); }, "path"_a,
      "writes the stimulation records CSV (the input of `corticomap map`)");

  using NO = NavigatorImportOptions;
  nv.attr("DEFAULT_LOCALITE_FRAME") = localite_frame_name(NO{}.localite_frame);  // for the CLI's --localite-frame
  def_options<NO>(nv, "read", &read_navigator,
                  "reads a Localite TriggerMarkers/InstrumentMarkers XML or a Brainsight text export", "path"_a);
  nv.def("records", &tracked_records, "session"_a, "responses"_a = py::none(), "muscles"_a = std::vector<std::string>{},
         "the tracked pulses with responses (the session's own or the given (n, m) ones, e.g. MEPs), untracked and "
         "incomplete pulses dropped and named");
  nv.def(
      "write_targets",
      [](const std::string& path, const std::string& format, const std::vector<Pose>& poses,
         const std::vector<std::string>& names) {
        write_navigator_targets(path, parse_navigator_format(format), poses, names);
      },
      "path"_a, "format"_a, "poses"_a, "names"_a = std::vector<std::string>{},
      "writes poses (n, 4, 4) ^W T_C (SimNIBS axes, world mm) as Localite InstrumentMarkers (format='localite') or "
      "a Brainsight target list (format='brainsight')");
  nv.def(
      "localite_image_from_world",
      [](const std::string& t1) { return localite_image_from_world(io::read_nifti_grid(t1)); }, "t1"_a,
      "^L T_W: world (NIfTI RAS mm) -> Localite's image frame of this T1 (image_frames.h)");
  nv.def(
      "brainsight_from_world", [](const std::string& t1) { return brainsight_from_world(io::read_nifti_grid(t1)); },
      "t1"_a, "^B T_W: world (NIfTI RAS mm) -> Brainsight's own frame of this T1 (image_frames.h)");
}

}  // namespace cm::py_bindings
