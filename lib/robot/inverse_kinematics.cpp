#include "robot/inverse_kinematics.h"

#include <cmath>
#include <sstream>

#include "core/validate.h"

namespace cm::robot {

namespace {
// acos arguments this far outside [-1, 1] are rounding at the workspace boundary, not misses.
constexpr double kBoundaryTolerance = 1e-10;

bool safe_acos(double x, double& out) {
  if (x > 1 + kBoundaryTolerance || x < -1 - kBoundaryTolerance || !std::isfinite(x)) return false;
  out = std::acos(std::max(-1.0, std::min(1.0, x)));
  return true;
}

// Z-Y-Z angles of m = Rz(t4) Ry(t5) Rz(t6) with sin(t5) of the given sign.
void wrist_angles(const Eigen::Matrix3d& m, bool flip, double& t4, double& t5, double& t6) {
  const double s5 = std::hypot(m(0, 2), m(1, 2));
  if (s5 < 1e-12) {
    t4 = 0;
    t5 = m(2, 2) > 0 ? 0.0 : M_PI;
    const Eigen::Matrix3d r = Eigen::AngleAxisd(-t5, Eigen::Vector3d::UnitY()).toRotationMatrix() * m;
    t6 = std::atan2(r(1, 0), r(0, 0));
    if (flip) {
      t4 = M_PI;
      t5 = -t5;
      t6 = t6 - M_PI;
    }  // same rotation, the other hand state
    return;
  }
  const double sg = flip ? -1.0 : 1.0;
  t5 = std::atan2(sg * s5, m(2, 2));
  t4 = std::atan2(sg * m(1, 2), sg * m(0, 2));
  t6 = std::atan2(sg * m(2, 1), -sg * m(2, 0));
}
}  // namespace

std::vector<IkSolution> inverse_kinematics_unlimited(const Robot& robot, const Pose& flange_pose) {
  require_rigid(flange_pose, "inverse kinematics: flange pose T");
  const auto& p = robot.opw;
  const Eigen::Matrix3d R = flange_pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d C = flange_pose.topRightCorner<3, 1>() - p.c4 * R.col(2);
  const double rho2 = C.x() * C.x() + C.y() * C.y() - p.b * p.b;
  std::vector<IkSolution> out;
  if (rho2 < 0) return out;
  const double r = std::sqrt(rho2), phi = std::atan2(C.y(), C.x()), beta = std::atan2(p.b, r);
  const double psi3 = std::atan2(p.a2, p.c3), k = std::hypot(p.a2, p.c3);
  for (int arm = 0; arm < 2; ++arm) {
    // arm 0: wrist centre in front of the joint-2 plane (x' = r); arm 1: behind it (x' = -r).
    const double t1 = arm == 0 ? phi - beta : phi + beta - M_PI;
    const double u = (arm == 0 ? r : -r) - p.a1, w = C.z() - p.c1;
    double g;
    if (!safe_acos((u * u + w * w - p.c2 * p.c2 - k * k) / (2 * p.c2 * k), g)) continue;
    for (int elbow = 0; elbow < 2; ++elbow) {
      const double gamma = elbow == 0 ? g : -g;  // theta3 + psi3
      const double t2 = std::atan2(u, w) - std::atan2(k * std::sin(gamma), p.c2 + k * std::cos(gamma));
      const double t3 = gamma - psi3;
      const Eigen::Matrix3d R0c =
          (Eigen::AngleAxisd(t1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(t2 + t3, Eigen::Vector3d::UnitY()))
              .toRotationMatrix();
      const Eigen::Matrix3d m = R0c.transpose() * R;
      for (int hand = 0; hand < 2; ++hand) {
        double t4, t5, t6;
        wrist_angles(m, hand == 1, t4, t5, t6);
        Eigen::Matrix<double, 6, 1> th;
        th << t1, t2, t3, t4, t5, t6;
        IkSolution s;
        s.q_deg = controller_joints(p, th);
        for (int i = 0; i < 6; ++i) s.q_deg[i] = std::remainder(s.q_deg[i], 360.0);
        s.configuration = arm | (elbow << 1) | (hand << 2);
        // At elbow or hand singularities two branches coincide; keep both: the caller may dedupe.
        out.push_back(s);
      }
    }
  }
  return out;
}

namespace {
// Appends every in-limit representative q_i + k * 360 of s (recursing over the joints).
void expand(const Robot& robot, IkSolution s, int joint, std::vector<IkSolution>& out) {
  if (joint == 6) {
    out.push_back(s);
    return;
  }
  const double base = s.q_deg[joint];
  const double lo = robot.lower_deg[joint], hi = robot.upper_deg[joint], tol = 1e-9;
  for (int kk = static_cast<int>(std::ceil((lo - tol - base) / 360.0)); base + kk * 360.0 <= hi + tol; ++kk) {
    s.q_deg[joint] = std::min(hi, std::max(lo, base + kk * 360.0));
    expand(robot, s, joint + 1, out);
  }
}
}  // namespace

std::vector<IkSolution> inverse_kinematics(const Robot& robot, const Pose& flange_pose) {
  std::vector<IkSolution> out;
  for (const auto& s : inverse_kinematics_unlimited(robot, flange_pose)) expand(robot, s, 0, out);
  return out;
}

std::string unreachable_reason(const Robot& robot, const Pose& flange_pose) {
  const auto raw = inverse_kinematics_unlimited(robot, flange_pose);
  const auto& p = robot.opw;
  if (raw.empty()) {
    const Eigen::Vector3d C = flange_pose.topRightCorner<3, 1>() - p.c4 * flange_pose.block<3, 1>(0, 2);
    std::ostringstream ss;
    ss << "workspace: wrist centre (" << C.x() << ", " << C.y() << ", " << C.z()
       << ") mm is out of the arm's reach (shoulder-to-wrist distance must lie within ["
       << std::abs(p.c2 - std::hypot(p.a2, p.c3)) << ", " << p.c2 + std::hypot(p.a2, p.c3) << "] mm)";
    return ss.str();
  }
  std::vector<IkSolution> ok;
  for (const auto& s : raw) expand(robot, s, 0, ok);
  if (!ok.empty()) return "";
  std::ostringstream ss;
  ss << "joint limit: ";
  for (size_t i = 0; i < raw.size(); ++i) {
    const auto& q = raw[i].q_deg;
    for (int j = 0; j < 6; ++j) {
      // the representative nearest to the range tells how far outside it the joint is
      double v = q[j];
      const double mid = 0.5 * (robot.lower_deg[j] + robot.upper_deg[j]);
      v += 360.0 * std::round((mid - v) / 360.0);
      if (v < robot.lower_deg[j] || v > robot.upper_deg[j]) {
        ss << (i ? "; " : "") << "configuration " << raw[i].configuration << ": joint " << j + 1 << " = " << v
           << " deg outside [" << robot.lower_deg[j] << ", " << robot.upper_deg[j] << "]";
        break;
      }
    }
  }
  return ss.str();
}

}  // namespace cm::robot
