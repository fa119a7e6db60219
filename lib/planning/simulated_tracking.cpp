#include "planning/simulated_tracking.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/enum_names.h"
#include "core/input_error.h"

namespace cm::planning {

Pose HeadMotion::at(double t) const {
  const double f = duration_s > 0 ? std::clamp((t - t0_s) / duration_s, 0.0, 1.0) : (t >= t0_s ? 1.0 : 0.0);
  Pose m = Pose::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(f * rotation_deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  Pose out = start * m;
  out.topRightCorner<3, 1>() += f * shift_mm;
  return out;
}

namespace {
const EnumNames<HeadMotionKind> kHeadMotionKinds = {{HeadMotionKind::still, "still"},
                                                    {HeadMotionKind::drift, "drift"},
                                                    {HeadMotionKind::step, "step"},
                                                    {HeadMotionKind::oscillation, "oscillation"},
                                                    {HeadMotionKind::wiggle, "wiggle"}};
}  // namespace

const char* head_motion_kind_name(HeadMotionKind k) { return enum_name(kHeadMotionKinds, k); }
HeadMotionKind parse_head_motion_kind(const std::string& name) {
  return parse_enum(kHeadMotionKinds, name, "head motion");
}

void HeadMotionScript::validate() const {
  if (!start.allFinite() || !direction.allFinite() || !axis.allFinite() || !std::isfinite(amplitude_mm) ||
      !std::isfinite(speed_mm_s) || !std::isfinite(rotation_deg) || !std::isfinite(t0_s) || !std::isfinite(period_s))
    throw InputError("head motion: every value must be finite");
  if (direction.norm() == 0 || axis.norm() == 0) throw InputError("head motion: direction and axis must be non-zero");
  if (!(speed_mm_s > 0) || !(period_s > 0)) throw InputError("head motion: speed and period must be > 0");
}

double HeadMotionScript::motion_end_s() const {
  switch (kind) {
    case HeadMotionKind::still:
      return t0_s;
    case HeadMotionKind::step:
      return t0_s + std::abs(amplitude_mm) / speed_mm_s;
    default:
      return INFINITY;
  }
}

Pose HeadMotionScript::at(double t) const {
  const double u = t - t0_s;
  double offset = 0, angle = 0;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = direction.normalized();
  if (u > 0) switch (kind) {
      case HeadMotionKind::still:
        break;
      case HeadMotionKind::drift:
        offset = speed_mm_s * u, angle = rotation_deg * u;
        break;
      case HeadMotionKind::step: {
        const double T = std::abs(amplitude_mm) / speed_mm_s, f = T > 0 ? std::min(1.0, u / T) : 1.0;
        offset = f * amplitude_mm, angle = f * rotation_deg;
        break;
      }
      case HeadMotionKind::oscillation: {
        const double w = std::sin(2 * M_PI * u / period_s);
        offset = amplitude_mm * w, angle = rotation_deg * w;
        break;
      }
      case HeadMotionKind::wiggle: {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> U(0, 2 * M_PI);
        const double periods[3] = {period_s, period_s / 2.3, period_s / 3.7};
        for (int axis_k = 0; axis_k < 3; ++axis_k)
          for (int k = 0; k < 3; ++k) shift[axis_k] += std::sin(2 * M_PI * u / periods[k] + U(rng)) / 3;
        shift *= amplitude_mm;
        angle = rotation_deg * shift.x() / std::max(1e-12, std::abs(amplitude_mm));
        break;
      }
    }
  Pose m = Pose::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  Pose out = start * m;
  out.topRightCorner<3, 1>() += offset * d + shift;
  return out;
}

SimulatedTracker::SimulatedTracker(double rate_hz, double jitter_mm, double jitter_deg, std::uint64_t seed)
    : rate_hz_(rate_hz), jitter_mm_(jitter_mm), jitter_deg_(jitter_deg), rng_(seed) {
  if (!(rate_hz > 0)) throw std::invalid_argument("SimulatedTracker: rate must be positive");
}

Pose SimulatedTracker::read(const Pose& truth) {
  std::normal_distribution<double> n(0.0, 1.0);
  Pose out = truth;
  if (jitter_deg_ > 0) {
    Eigen::Vector3d axis(n(rng_), n(rng_), n(rng_));
    const double angle = jitter_deg_ * n(rng_) * M_PI / 180.0;
    out.topLeftCorner<3, 3>() =
        truth.topLeftCorner<3, 3>() * Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  }
  if (jitter_mm_ > 0) out.topRightCorner<3, 1>() += jitter_mm_ * Eigen::Vector3d(n(rng_), n(rng_), n(rng_));
  return out;
}

}  // namespace cm::planning
