// corticomap.planning: pitch relaxation (Eq. 3.26 about the axis across the handle), the
// motion-compensation loop simulation (planning/compensation_simulation.h) and the force-sensor
// approach (planning/force_sensor.h). The collision-checked plan_trajectory workflow is in
// bind_planning_head.cpp. Results are classes with read-only attributes and to_dict() from the
// library's one to_json.
#include "convert.h"
#include "planning/compensation_simulation.h"
#include "planning/force_sensor.h"
#include "planning/pitch_relaxation.h"
#include "robot/forward_kinematics.h"

namespace cm::py_bindings {
namespace {
using namespace cm::planning;
using Window = std::pair<double, double>;
}  // namespace

void bind_planning_safety(py::module_& m) {
  auto pl = m.def_submodule("planning");
  pl.def("relax_pitch", [](const Pose& pose, double deg) { return Pose(relax_pitch(pose, deg)); }, py::arg("pose"),
         py::arg("deg"),
         "Eq. (3.26): the coil pose (4x4) turned about its own x axis, the axis across the handle ([Matthaeus2008]'s "
         "y axis, footnote 10), by deg; deg > 0 brings the handle end towards the head and raises the front rim.");

  py::class_<LoopResult> loop(pl, "LoopResult",
                              "planning.simulate_compensation_loop: latency_s and compensation_time_s (-1: not "
                              "reached), loop_rate_hz, loops, moves, refused, rms/max/final_error_mm, rms_error_deg, "
                              "stopped (a safety monitor stopped the robot) at stop_t_s");
  fields(loop, "latency_s", &LoopResult::latency_s, "compensation_time_s", &LoopResult::compensation_time_s,
         "loop_rate_hz", &LoopResult::loop_rate_hz, "loops", &LoopResult::loops, "moves", &LoopResult::moves, "refused",
         &LoopResult::refused, "rms_error_mm", &LoopResult::rms_error_mm, "max_error_mm", &LoopResult::max_error_mm,
         "final_error_mm", &LoopResult::final_error_mm, "rms_error_deg", &LoopResult::rms_error_deg, "stopped",
         &LoopResult::stopped, "stop_t_s", &LoopResult::stop_t_s)
      .def("to_dict", [](const LoopResult& r, bool samples) { return to_json(r, samples); }, py::arg("samples") = true,
           "the JSON of `corticomap simulate compensation` (without its motion and robot keys)");
  const LoopSettings S;
  const HeadMotionScript H;
  pl.def(
      "simulate_compensation_loop",
      [](const std::string& motion, double amplitude, double head_speed, double period, double rotation, double t0,
         const std::optional<Eigen::Vector3d>& direction, double duration, double rate, Window jitter,
         double tracker_latency, double dropout, const std::vector<Window>& dropout_windows, int average, bool predict,
         double horizon, double speed, double acceleration, double command_latency, double max_step,
         double max_joint_speed_fraction, double max_coil_speed, double max_marker_loss, double max_head_speed,
         double v_crit, int velocity_average, const std::optional<Window>& fault, double sample_rate,
         unsigned long long seed) {
        const robot::Robot viper = robot::Robot::load("adept-viper-s850");
        const CompensationScenario sc = thesis_step_scenario(viper);
        HeadMotionScript h;
        h.kind = parse_head_motion_kind(motion);
        h.start = sc.head.start;
        h.amplitude_mm = amplitude, h.speed_mm_s = head_speed, h.period_s = period, h.rotation_deg = rotation;
        h.t0_s = t0, h.seed = seed;
        const Pose coil = rigid_inverse(sc.frames.robot_from_tracker) * robot::forward_kinematics(viper, sc.start_deg) *
                          rigid_inverse(sc.frames.coil_from_flange);
        h.direction = direction.value_or(h.start.topRightCorner<3, 1>() - coil.topRightCorner<3, 1>());
        LoopSettings s;
        s.duration_s = duration, s.tracker_rate_hz = rate, s.tracker_jitter_mm = jitter.first;
        s.tracker_jitter_deg = jitter.second, s.tracker_latency_s = tracker_latency, s.dropout_probability = dropout;
        s.dropouts = dropout_windows, s.average = average, s.predict = predict, s.prediction_horizon_s = horizon;
        s.speed_fraction = speed / 100, s.acceleration_fraction = acceleration / 100;
        s.command_latency_s = command_latency, s.max_step_deg = robot::Joints::Constant(max_step);
        s.safety.joint_speed_fraction = max_joint_speed_fraction, s.safety.max_coil_speed_mm_s = max_coil_speed;
        s.safety.max_marker_loss_s = max_marker_loss, s.safety.max_head_speed_mm_s = max_head_speed;
        s.safety.v_crit_mm_s = v_crit, s.safety.velocity_average = velocity_average;
        if (fault) s.fault_t_s = fault->first, s.fault_speed_mm_s = fault->second;
        s.sample_rate_hz = sample_rate, s.seed = seed;
        py::gil_scoped_release release;
        return simulate_compensation_loop(viper, sc.frames, sc.start_deg, h, s);
      },
      py::arg("motion") = head_motion_kind_name(H.kind), py::arg("amplitude") = H.amplitude_mm,
      py::arg("head_speed") = H.speed_mm_s, py::arg("period") = H.period_s, py::arg("rotation") = H.rotation_deg,
      py::arg("t0") = H.t0_s, py::arg("direction") = py::none(), py::arg("duration") = S.duration_s,
      py::arg("rate") = S.tracker_rate_hz, py::arg("jitter") = Window(S.tracker_jitter_mm, S.tracker_jitter_deg),
      py::arg("tracker_latency") = S.tracker_latency_s, py::arg("dropout") = S.dropout_probability,
      py::arg("dropout_windows") = S.dropouts, py::arg("average") = S.average, py::arg("predict") = S.predict,
      py::arg("horizon") = S.prediction_horizon_s, py::arg("speed") = 100 * S.speed_fraction,
      py::arg("acceleration") = 100 * S.acceleration_fraction, py::arg("command_latency") = S.command_latency_s,
      py::arg("max_step") = S.max_step_deg[0], py::arg("max_joint_speed_fraction") = S.safety.joint_speed_fraction,
      py::arg("max_coil_speed") = S.safety.max_coil_speed_mm_s, py::arg("max_marker_loss") = S.safety.max_marker_loss_s,
      py::arg("max_head_speed") = S.safety.max_head_speed_mm_s, py::arg("v_crit") = S.safety.v_crit_mm_s,
      py::arg("velocity_average") = S.safety.velocity_average, py::arg("fault") = py::none(),
      py::arg("sample_rate") = S.sample_rate_hz, py::arg("seed") = S.seed,
      "`corticomap simulate compensation`: the motion-compensation loop of the example set-up (Viper s850, head "
      "marker 130 mm from the coil) against a head motion script (direction default: from the coil to the head "
      "marker); speed and acceleration in % of the robot's maxima; same options and JSON keys as the CLI.");

  fields(result_class<ApproachResult>(pl, "ApproachResult",
                                      "planning.simulate_contact: contact_time_s, detect_time_s (-1: none), "
                                      "max_penetration_mm, penetration_bound_mm, final_distance_mm (> 0: clear), "
                                      "stopped, emergency, backed_off, the trace t_s, distance_mm, force_N"),
         "contact_time_s", &ApproachResult::contact_time_s, "detect_time_s", &ApproachResult::detect_time_s,
         "max_penetration_mm", &ApproachResult::max_penetration_mm, "penetration_bound_mm",
         &ApproachResult::penetration_bound_mm, "final_distance_mm", &ApproachResult::final_distance_mm, "stopped",
         &ApproachResult::stopped, "emergency", &ApproachResult::emergency, "backed_off", &ApproachResult::backed_off,
         "t_s", &ApproachResult::t_s, "distance_mm", &ApproachResult::distance_mm, "force_N", &ApproachResult::force_N);
  const ForceSensorModel FM;
  const ApproachSettings A;
  pl.def(
      "simulate_contact",
      [](double start_distance, double surface_error, double approach_speed, double deceleration, double tilt,
         bool baseline, double rate, double noise, double mass, double stiffness, double weak, double strong,
         double back_off, double duration, unsigned long long seed) {
        ForceSensorModel s;
        s.rate_hz = rate, s.noise_N = noise, s.coil_mass_kg = mass, s.contact_stiffness_N_per_mm = stiffness;
        s.weak_contact_N = weak, s.strong_contact_N = strong, s.back_off_mm = back_off;
        ApproachSettings a;
        a.start_distance_mm = start_distance, a.surface_error_mm = surface_error, a.speed_mm_s = approach_speed;
        a.deceleration_mm_s2 = deceleration, a.tilt_deg = tilt, a.use_baseline = baseline, a.duration_s = duration;
        a.seed = seed;
        return simulate_contact_approach(s, a);
      },
      py::arg("start_distance") = A.start_distance_mm, py::arg("surface_error") = A.surface_error_mm,
      py::arg("approach_speed") = A.speed_mm_s, py::arg("deceleration") = A.deceleration_mm_s2,
      py::arg("tilt") = A.tilt_deg, py::arg("baseline") = A.use_baseline, py::arg("rate") = FM.rate_hz,
      py::arg("noise") = FM.noise_N, py::arg("mass") = FM.coil_mass_kg,
      py::arg("stiffness") = FM.contact_stiffness_N_per_mm, py::arg("weak") = FM.weak_contact_N,
      py::arg("strong") = FM.strong_contact_N, py::arg("back_off") = FM.back_off_mm, py::arg("duration") = A.duration_s,
      py::arg("seed") = A.seed,
      "`corticomap simulate contact`: the force-sensor approach ([Matthaeus2008] Sec. 3.5.1): contact -> normal "
      "stop and back off, strong force -> emergency stop; judged against the approach's baseline reading (the "
      "coil weight).");
}

}  // namespace cm::py_bindings
