#include "planning/collision_check.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "core/input_error.h"
#include "robot/forward_kinematics.h"
#include "robot/link_geometry.h"

namespace cm::planning {

namespace {
constexpr double kCell = 20;  // mm, edge of the cells that group casing samples (sub-cells: half)
constexpr int kMaxMotionSamples = 1 << 16;

double rotation_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1) / 2, -1.0, 1.0);
  return std::acos(c) * 180 / M_PI;
}
}  // namespace

void CollisionModel::validate() const {
  if (!(max_step_mm > 0) || !(max_step_deg > 0) || !(link_sample_mm > 0) || !std::isfinite(max_step_mm) ||
      !std::isfinite(max_step_deg) || !std::isfinite(link_sample_mm) || !std::isfinite(link_clearance_mm))
    throw InputError("collision model: the motion steps (mm, deg) and the link sampling must be finite and > 0");
  casing_part_samples(casing);
}

std::string Contact::describe() const {
  if (!collides) return "clear";
  std::ostringstream ss;
  ss.precision(3);
  ss << part << " " << depth_mm << " mm inside the head";
  if (s >= 0) ss << " at s = " << s << " of the move";
  return ss.str();
}

CollisionChecker::CollisionChecker(const headsurface::HeadSurface& head, const CollisionModel& model,
                                   const robot::Robot* robot, const Pose& image_from_robot, const Pose& flange_to_coil)
    : head_(head), model_(model), robot_(robot), image_from_robot_(image_from_robot), flange_to_coil_(flange_to_coil) {
  model.validate();
  if (!image_from_robot.allFinite() || !flange_to_coil.allFinite())
    throw InputError("collision model: the image-to-robot or tool transform is not finite");
  samples_ = casing_part_samples(model.casing);
  auto make_cell = [&](const std::vector<int>& members) {
    Cell c;
    c.centre.setZero();
    for (int m : members) c.centre += samples_.points.row(m).transpose();
    c.centre /= static_cast<double>(members.size());
    c.radius = 0;
    for (int m : members) c.radius = std::max(c.radius, (samples_.points.row(m).transpose() - c.centre).norm());
    return c;
  };
  auto group = [&](const std::vector<int>& members, double edge) {
    std::map<std::tuple<int, int, int, int>, std::vector<int>> g;
    for (int r : members) {
      const Eigen::Vector3d p = samples_.points.row(r).transpose();
      g[{samples_.part[r], static_cast<int>(std::floor(p.x() / edge)), static_cast<int>(std::floor(p.y() / edge)),
         static_cast<int>(std::floor(p.z() / edge))}]
          .push_back(r);
    }
    return g;
  };
  std::vector<int> all(samples_.points.rows());
  for (long r = 0; r < samples_.points.rows(); ++r) {
    all[r] = static_cast<int>(r);
    max_radius_ = std::max(max_radius_, samples_.points.row(r).norm());
  }
  for (auto& [key, members] : group(all, kCell)) {
    Cell c = make_cell(members);
    for (auto& [k2, leaf] : group(members, kCell / 2)) {
      Cell l = make_cell(leaf);
      l.members = leaf;
      c.sub.push_back(std::move(l));
    }
    cells_.push_back(std::move(c));
  }
  links_ = model.check_links && robot && robot->link_radii_mm.size() == 5;
}

void CollisionChecker::check_cell(const Cell& c, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double& deepest,
                                  Contact& out, double& slack) const {
  const double tol = model_.casing.contact_tolerance_mm;
  const double bound = head_.signed_distance(R * c.centre + t) - c.radius;  // below every member's
  if (bound > -tol) {                                                       // no member can be deeper
    slack = std::min(slack, bound + tol);
    return;
  }
  for (const Cell& s : c.sub) check_cell(s, R, t, deepest, out, slack);
  for (int m : c.members) {
    const Eigen::Vector3d p = R * samples_.points.row(m).transpose() + t;
    const double sd = head_.signed_distance(p);
    slack = std::min(slack, sd + tol);
    if (sd < deepest) {
      deepest = sd;
      out.collides = true;
      out.part = casing_part_name(samples_.part[m]);
      out.depth_mm = -sd;
      out.point = p;
    }
  }
}

Contact CollisionChecker::coil_pose(const Pose& image_coil) const {
  double slack = 0;
  return coil_pose(image_coil, slack);
}

Contact CollisionChecker::coil_pose(const Pose& image_coil, double& slack) const {
  if (!image_coil.allFinite()) throw InputError("collision check: the coil pose is not finite");
  Contact out;
  double deepest = -model_.casing.contact_tolerance_mm;  // report the deepest sample beyond the tolerance
  const Eigen::Matrix3d R = image_coil.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = image_coil.topRightCorner<3, 1>();
  slack = std::numeric_limits<double>::infinity();
  for (const Cell& c : cells_) check_cell(c, R, t, deepest, out, slack);
  return out;
}

Contact CollisionChecker::joints(const robot::Joints& q, bool include_coil) const {
  double slack = 0;
  return joints(q, include_coil, slack);
}

Contact CollisionChecker::joints(const robot::Joints& q, bool include_coil, double& slack) const {
  if (!q.allFinite()) throw InputError("collision check: joint values are not finite");
  if (!robot_) throw std::logic_error("CollisionChecker::joints needs a robot");
  Contact out;
  slack = std::numeric_limits<double>::infinity();
  if (include_coil) {
    out = coil_pose(image_from_robot_ * robot::forward_kinematics(*robot_, q) * flange_to_coil_, slack);
    if (out.collides) return out;
  }
  if (!links_) return out;
  const auto segs = robot::link_segments(*robot_, q);
  const Eigen::Matrix3d R = image_from_robot_.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = image_from_robot_.topRightCorner<3, 1>();
  for (int k = 0; k < 5; ++k) {
    const double r = robot_->link_radii_mm[k];
    const Eigen::Vector3d a = R * segs[k].a + t, b = R * segs[k].b + t;
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / model_.link_sample_mm)));
    const double cover = std::sqrt(r * r + 0.25 * (len / n) * (len / n));
    // The whole capsule lies within len/2 + r of its midpoint; every axis sample within len/2.
    const double mid = head_.signed_distance((a + b) / 2);
    if (mid - len / 2 - r > model_.link_clearance_mm) {
      slack = std::min(slack, mid - len / 2 - cover - model_.link_clearance_mm);
      continue;
    }
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n);
      const double sd = head_.signed_distance(p);
      slack = std::min(slack, sd - cover - model_.link_clearance_mm);
      if (sd - cover < model_.link_clearance_mm) {
        out.collides = true;
        out.part = "link " + std::to_string(k + 1);
        out.depth_mm = std::max(0.0, cover - sd);
        out.point = p;
        return out;
      }
    }
  }
  return out;
}

std::vector<double> CollisionChecker::motion_samples(const robot::Joints& a, const robot::Joints& b) const {
  if (!robot_) throw std::logic_error("CollisionChecker::motion needs a robot");
  struct Probe {
    Eigen::Matrix3d R;
    Eigen::Vector3d c;
    std::array<Eigen::Vector3d, 5> ends;
  };
  auto probe = [&](double s) {
    const robot::Joints q = a + s * (b - a);
    const Pose F = robot::forward_kinematics(*robot_, q);
    const Pose C = F * flange_to_coil_;
    Probe p{C.topLeftCorner<3, 3>(), C.topRightCorner<3, 1>(), {}};
    const auto segs = robot::link_segments(*robot_, q);
    for (int k = 0; k < 5; ++k) p.ends[k] = segs[k].b;
    return p;
  };
  auto ok = [&](const Probe& u, const Probe& v) {
    const double ang = rotation_deg(u.R, v.R);
    if (ang > model_.max_step_deg) return false;
    if ((u.c - v.c).norm() + ang * M_PI / 180 * max_radius_ > model_.max_step_mm) return false;
    if (links_)
      for (int k = 0; k < 5; ++k)
        if ((u.ends[k] - v.ends[k]).norm() > model_.max_step_mm) return false;
    return true;
  };
  // Start from the end-point chord, double until every consecutive pair satisfies the bounds.
  const Probe pa = probe(0), pb = probe(1);
  double chord = (pa.c - pb.c).norm() + rotation_deg(pa.R, pb.R) * M_PI / 180 * max_radius_;
  for (int k = 0; k < 5; ++k) chord = std::max(chord, (pa.ends[k] - pb.ends[k]).norm());
  int n = std::max({1, static_cast<int>(std::ceil(chord / model_.max_step_mm)),
                    static_cast<int>(std::ceil(rotation_deg(pa.R, pb.R) / model_.max_step_deg))});
  for (;; n *= 2) {
    std::vector<Probe> P;
    P.reserve(n + 1);
    for (int i = 0; i <= n; ++i) P.push_back(i == 0 ? pa : i == n ? pb : probe(static_cast<double>(i) / n));
    bool good = true;
    for (int i = 0; i < n && good; ++i) good = ok(P[i], P[i + 1]);
    if (good || n >= kMaxMotionSamples) {
      std::vector<double> s(n + 1);
      for (int i = 0; i <= n; ++i) s[i] = static_cast<double>(i) / n;
      return s;
    }
  }
}

Contact CollisionChecker::motion(const robot::Joints& a, const robot::Joints& b, int* samples) const {
  if (!a.allFinite() || !b.allFinite()) throw InputError("collision check: joint values are not finite");
  const auto S = motion_samples(a, b);
  if (samples) *samples = static_cast<int>(S.size());
  // Bisection order: the end points, then midpoints of ever finer halvings, each sample once.
  const int n = static_cast<int>(S.size()) - 1;
  std::vector<char> seen(n + 1, 0);
  std::vector<double> order;
  auto visit = [&](int i) {
    if (!seen[i]) seen[i] = 1, order.push_back(S[i]);
  };
  visit(0), visit(n);
  for (int parts = 2; parts < 2 * n; parts *= 2)
    for (int k = 1; k < parts; k += 2) visit(static_cast<int>(std::lround(static_cast<double>(k) * n / parts)));
  for (int i = 0; i <= n; ++i) visit(i);
  // Between consecutive samples every casing/handle point and every link-axis point moves at most
  // max_step_mm (the sampling's guarantee; the link axes are chains of the checked link ends), and the
  // signed distance is 1-Lipschitz: a sample whose checked points are all `slack` mm short of a collision
  // clears its floor(slack / max_step_mm) neighbours on either side, which are skipped. The result is
  // that of checking every sample in this order (colliding samples are never skipped).
  const bool guaranteed = n < kMaxMotionSamples;
  std::vector<char> clear(n + 1, 0);
  for (double s : order) {
    const int i = static_cast<int>(std::lround(s * n));
    if (clear[i]) continue;
    double slack = 0;
    Contact c = joints(a + s * (b - a), true, slack);
    if (c.collides) {
      c.s = s;
      return c;
    }
    if (!guaranteed || !(slack > 0)) continue;
    const long reach = std::min<long>(n, static_cast<long>(std::floor(slack / model_.max_step_mm)));
    for (long j = std::max<long>(0, i - reach); j <= std::min<long>(n, i + reach); ++j) clear[j] = 1;
  }
  return {};
}

}  // namespace cm::planning
