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
  pl.def(
      "relax_pitch", [](const Pose& pose, double deg) { return Pose(relax_pitch(pose, deg)); }, "pose"_a, "deg"_a,
      "Eq. (3.26): the coil pose (4x4) turned about its own x axis, the axis across the handle ([Matthaeus2008]'s "
      "y axis, footnote 10), by deg; deg > 0 brings the handle end towards the head and raises the front rim.");

  py::class_<LoopResult> loop(pl, "LoopResult",
                              "planning.simulate_compensation_loop: latency_s and compensation_time_s (-1: not "
                              "reached), loop_rate_hz, loops, moves, refused, rms/max/final_error_mm, rms_error_deg, "
                              "stopped (a safety monitor stopped the robot) at stop_t_s");
  CM_MEMBERS(loop, def_readonly, LoopResult, latency_s, compensation_time_s, loop_rate_hz, loops, moves, refused,
             rms_error_mm, max_error_mm, final_error_mm, rms_error_deg, stopped, stop_t_s)
      .def(
          "to_dict", [](const LoopResult& r, bool samples) { return to_json(r, samples); }, "samples"_a = true,
          "the JSON of `corticomap simulate compensation` (without its motion and robot keys)");
  bind_option_classes<HeadMotionScript, LoopSettings, ForceSensorModel, ApproachSettings>(pl);
  def_options<HeadMotionScript, LoopSettings>(
      pl, "simulate_compensation_loop",
      [](const std::optional<Eigen::Vector3d>& direction, const HeadMotionScript& h, const LoopSettings& s) {
        return simulate_example_loop(robot::Robot::load("adept-viper-s850"), h, direction, s);
      },
      "`corticomap simulate compensation`: the motion-compensation loop of the example set-up (Viper s850, head "
      "marker 130 mm from the coil) against a head motion script (direction default: from the coil to the head "
      "marker); same options and JSON keys as the CLI.",
      "direction"_a = py::none());

  CM_CLASS(pl, ApproachResult,
           "planning.simulate_contact: contact_time_s, detect_time_s (-1: none), max_penetration_mm, "
           "penetration_bound_mm, final_distance_mm (> 0: clear), stopped, emergency, backed_off, the trace t_s, "
           "distance_mm, force_N",
           contact_time_s, detect_time_s, max_penetration_mm, penetration_bound_mm, final_distance_mm, stopped,
           emergency, backed_off, t_s, distance_mm, force_N);
  def_options<ForceSensorModel, ApproachSettings>(
      pl, "simulate_contact", &simulate_contact_approach,
      "`corticomap simulate contact`: the force-sensor approach ([Matthaeus2008] Sec. 3.5.1): contact "
      "-> normal stop and back off, strong force -> emergency stop; judged against the approach's "
      "baseline reading (the coil weight).");
}

}  // namespace cm::py_bindings
