// corticomap.planning: pitch relaxation (Eq. 3.26 about the axis across the handle), the
// motion-compensation loop simulation (planning/compensation_simulation.h) and the force-sensor
// approach (planning/force_sensor.h). The collision-checked plan_trajectory workflow is in
// bind_planning_head.cpp. Results are classes with read-only attributes and to_dict() from the
// library's one to_json.
#include "convert.h"
#include "planning/compensation_simulation.h"
#include "planning/force_sensor.h"
#include "planning/pitch_relaxation.h"

namespace cm::py_bindings {
namespace {
using namespace cm::planning;
}  // namespace

void bind_planning_safety(py::module_& m) {
  auto pl = m.def_submodule("planning");
  pl.def("relax_pitch", &relax_pitch, "pose"_a, "deg"_a,
         "Eq. (3.26): the coil pose (4x4) turned about its own x axis, the axis across the handle ([Matthaeus2008]'s "
         "y axis, footnote 10), by deg; deg > 0 brings the handle end towards the head and raises the front rim.");

  bind_result<LoopResult>(pl).def(
      "to_dict", [](const LoopResult& r, bool samples) { return to_json(r, samples); }, "samples"_a = true,
      "the JSON of `corticomap simulate compensation` (without its motion and robot keys)");
  def_options<HeadMotionScript, LoopSettings>(
      pl, "simulate_compensation_loop",
      [](const std::optional<Eigen::Vector3d>& direction, const HeadMotionScript& h, const LoopSettings& s) {
        return simulate_example_loop(robot::Robot::load("adept-viper-s850"), h, direction, s);
      },
      "`corticomap simulate compensation`: the motion-compensation loop of the example set-up (Viper s850, head "
      "marker 130 mm from the coil) against a head motion script (direction default: from the coil to the head "
      "marker); same options and JSON keys as the CLI.",
      "direction"_a = py::none());

  bind_result<ApproachResult>(pl);
  def_options<ForceSensorModel, ApproachSettings>(
      pl, "simulate_contact", &simulate_contact_approach,
      "`corticomap simulate contact`: the force-sensor approach ([Matthaeus2008] Sec. 3.5.1): contact "
      "-> normal stop and back off, strong force -> emergency stop; judged against the approach's "
      "baseline reading (the coil weight).");
}

}  // namespace cm::py_bindings
