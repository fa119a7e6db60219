// Forward kinematics vs an independent chain of elementary transforms and vs ViSP's closed-form model
// of the Viper s850; inverse kinematics round trips; Jacobian vs finite differences of FK.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/input_error.h"
#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"
#include "robot/jacobian.h"
#include "robot/robot_model.h"

using namespace cm::robot;
using cm::Pose;

namespace {
constexpr double kDeg = M_PI / 180.0;
const char* kRobots[] = {"kuka-kr6-r700", "abb-irb2400", "adept-viper-s850"};

Joints random_joints(const Robot& r, std::mt19937_64& rng) {
  Joints q;
  for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(r.lower_deg[i], r.upper_deg[i])(rng);
  return q;
}

// The OPW chain written as a product of elementary motions (Brandstoetter et al. 2014, Fig. 1).
Pose chain_fk(const Robot& r, const Joints& q) {
  const auto t = model_angles(r.opw, q);
  const auto& p = r.opw;
  using Eigen::AngleAxisd;
  using Eigen::Translation3d;
  using Eigen::Vector3d;
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  T = T * AngleAxisd(t[0], Vector3d::UnitZ()) * Translation3d(p.a1, p.b, p.c1) * AngleAxisd(t[1], Vector3d::UnitY()) *
      Translation3d(0, 0, p.c2) * AngleAxisd(t[2], Vector3d::UnitY()) * Translation3d(p.a2, 0, p.c3) *
      AngleAxisd(t[3], Vector3d::UnitZ()) * AngleAxisd(t[4], Vector3d::UnitY()) * AngleAxisd(t[5], Vector3d::UnitZ()) *
      Translation3d(0, 0, p.c4);
  return T.matrix();
}

// ViSP vpViper::get_fMe with the Viper s850 constants (a1 75, a2 365, a3 90, d1 335, d4 405, d6 80).
Pose visp_viper_fk(const Joints& qd) {
  const double a1 = 75, a2 = 365, a3 = 90, d1 = 335, d4 = 405, d6 = 80;
  const double q1 = qd[0] * kDeg, q2 = qd[1] * kDeg, q3 = qd[2] * kDeg, q4 = qd[3] * kDeg, q5 = qd[4] * kDeg,
               q6 = qd[5] * kDeg;
  const double c1 = cos(q1), s1 = sin(q1), c2 = cos(q2), s2 = sin(q2), c4 = cos(q4), s4 = sin(q4), c5 = cos(q5),
               s5 = sin(q5), c6 = cos(q6), s6 = sin(q6), c23 = cos(q2 + q3), s23 = sin(q2 + q3);
  Pose M = Pose::Identity();
  M(0, 0) = c1 * (c23 * (c4 * c5 * c6 - s4 * s6) - s23 * s5 * c6) - s1 * (s4 * c5 * c6 + c4 * s6);
  M(1, 0) = -s1 * (c23 * (-c4 * c5 * c6 + s4 * s6) + s23 * s5 * c6) + c1 * (s4 * c5 * c6 + c4 * s6);
  M(2, 0) = s23 * (s4 * s6 - c4 * c5 * c6) - c23 * s5 * c6;
  M(0, 1) = -c1 * (c23 * (c4 * c5 * s6 + s4 * c6) - s23 * s5 * s6) + s1 * (s4 * c5 * s6 - c4 * c6);
  M(1, 1) = -s1 * (c23 * (c4 * c5 * s6 + s4 * c6) - s23 * s5 * s6) - c1 * (s4 * c5 * s6 - c4 * c6);
  M(2, 1) = s23 * (c4 * c5 * s6 + s4 * c6) + c23 * s5 * s6;
  M(0, 2) = c1 * (c23 * c4 * s5 + s23 * c5) - s1 * s4 * s5;
  M(1, 2) = s1 * (c23 * c4 * s5 + s23 * c5) + c1 * s4 * s5;
  M(2, 2) = -s23 * c4 * s5 + c23 * c5;
  M(0, 3) = c1 * (c23 * (c4 * s5 * d6 - a3) + s23 * (c5 * d6 + d4) + a1 + a2 * c2) - s1 * s4 * s5 * d6;
  M(1, 3) = s1 * (c23 * (c4 * s5 * d6 - a3) + s23 * (c5 * d6 + d4) + a1 + a2 * c2) + c1 * s4 * s5 * d6;
  M(2, 3) = s23 * (a3 - c4 * s5 * d6) + c23 * (c5 * d6 + d4) - a2 * s2 + d1;
  return M;
}
}  // namespace

TEST(Robot, LoadsShippedRobotsByName) {
  for (const char* name : kRobots) {
    const Robot r = Robot::load(name);
    EXPECT_EQ(r.name, name);
    EXPECT_FALSE(r.source.empty());
  }
  const Robot k = Robot::load("kuka-kr6-r700");
  EXPECT_EQ(k.opw.a1, 25);
  EXPECT_EQ(k.opw.a2, -35);
  EXPECT_EQ(k.opw.c4, 80);
  EXPECT_EQ(k.opw.offsets_deg[1], -90);
  EXPECT_EQ(k.opw.signs[0], -1);
  EXPECT_EQ(k.opw.signs[5], -1);
}

TEST(Robot, BadDefinitionsAreInputErrors) {
  EXPECT_THROW(Robot::load("no-such-robot"), cm::InputError);
  EXPECT_THROW(parse_robot_json("{\"opw\": {\"a1\": 1}}", "x.json"), cm::InputError);
  EXPECT_THROW(parse_robot_json("not json", "x.json"), cm::InputError);
  for (const char* text : {R"({"name": 5.5})", R"({"source": ["a"]})"}) {  // fuzz_robot: not strings
    try {
      parse_robot_json(text, "x.json");
      ADD_FAILURE() << text;
    } catch (const cm::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("must be a string"), std::string::npos) << e.what();
    }
  }
  try {
    parse_robot_json(R"({"opw": {"a1":0,"a2":0,"b":0,"c1":1,"c2":1,"c3":1,"c4":1}, "signs": [1,1,2,1,1,1],
      "joint_lower_deg": [-1,-1,-1,-1,-1,-1], "joint_upper_deg": [1,1,1,1,1,1]})",
                     "bad.json");
    FAIL();
  } catch (const cm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("signs'[2]"), std::string::npos) << e.what();
  }
}

TEST(ForwardKinematics, MatchesElementaryChain) {
  std::mt19937_64 rng(1);
  for (const char* name : kRobots) {
    const Robot r = Robot::load(name);
    for (int n = 0; n < 500; ++n) {
      const Joints q = random_joints(r, rng);
      EXPECT_LE((forward_kinematics(r, q) - chain_fk(r, q)).cwiseAbs().maxCoeff(), 1e-9) << name;
    }
  }
}

TEST(ForwardKinematics, ViperMatchesViSPClosedForm) {
  const Robot r = Robot::load("adept-viper-s850");
  std::mt19937_64 rng(2);
  for (int n = 0; n < 500; ++n) {
    const Joints q = random_joints(r, rng);
    EXPECT_LE((forward_kinematics(r, q) - visp_viper_fk(q)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// Acceptance: 10,000 random joint vectors per robot; the original is among the solutions within
// 1e-6 deg and FK of every solution reproduces the pose within 1e-6 mm (rotation within 1e-9).
TEST(InverseKinematics, RoundTrip10000PerRobot) {
  std::mt19937_64 rng(3);
  for (const char* name : kRobots) {
    const Robot r = Robot::load(name);
    double worst_joint = 0, worst_mm = 0, worst_rot = 0;
    int found = 0;
    for (int n = 0; n < 10000; ++n) {
      const Joints q = random_joints(r, rng);
      const Pose T = forward_kinematics(r, q);
      const auto sols = inverse_kinematics(r, T);
      double best = 1e300;
      for (const auto& s : sols) {
        ASSERT_TRUE(within_limits(r, s.q_deg));
        best = std::min(best, (s.q_deg - q).cwiseAbs().maxCoeff());
        const Pose F = forward_kinematics(r, s.q_deg);
        worst_mm = std::max(worst_mm, (F.topRightCorner<3, 1>() - T.topRightCorner<3, 1>()).norm());
        worst_rot = std::max(worst_rot, (F.topLeftCorner<3, 3>() - T.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff());
        EXPECT_EQ(s.configuration, configuration_of(r, s.q_deg));
      }
      if (best <= 1e-6) ++found;
      worst_joint = std::max(worst_joint, best);
    }
    EXPECT_EQ(found, 10000) << name << " worst joint error " << worst_joint << " deg";
    EXPECT_LE(worst_mm, 1e-6) << name;
    EXPECT_LE(worst_rot, 1e-9) << name;
  }
}

TEST(InverseKinematics, EightDistinctConfigurationsForAGenericPose) {
  const Robot r = Robot::load("kuka-kr6-r700");
  Joints q;
  q << 10, -80, 60, 30, 40, 20;
  const auto raw = inverse_kinematics_unlimited(r, forward_kinematics(r, q));
  ASSERT_EQ(raw.size(), 8u);
  int seen = 0;
  for (const auto& s : raw) seen |= 1 << s.configuration;
  EXPECT_EQ(seen, 255);
}

// Sec. 3.2.3: a joint with a range beyond 360 deg reaches one angle at q and q +- 360.
TEST(InverseKinematics, WrappingJointsGiveBothRepresentatives) {
  const Robot r = Robot::load("kuka-kr6-r700");  // A6: +-350 deg
  Joints q;
  q << 10, -80, 60, 30, 40, 20;
  int with20 = 0, with340 = 0;
  for (const auto& s : inverse_kinematics(r, forward_kinematics(r, q))) {
    if (std::abs(s.q_deg[5] - 20) < 1e-6) ++with20;
    if (std::abs(s.q_deg[5] + 340) < 1e-6) ++with340;
  }
  EXPECT_GE(with20, 1);
  EXPECT_EQ(with20, with340);
}

TEST(InverseKinematics, UnreachableSaysWhy) {
  const Robot r = Robot::load("kuka-kr6-r700");
  Pose far = Pose::Identity();
  far(0, 3) = 2000;
  EXPECT_TRUE(inverse_kinematics(r, far).empty());
  EXPECT_EQ(unreachable_reason(r, far).rfind("workspace", 0), 0u) << unreachable_reason(r, far);
  // Pointing the flange straight down at a spot just above the base needs joints beyond limits.
  Joints q;
  q << 0, -90, 90, 0, 0, 0;
  EXPECT_EQ(unreachable_reason(r, forward_kinematics(r, q)), "");
  Robot narrow = r;
  narrow.lower_deg[4] = 10;  // hand limit that no configuration of this pose satisfies
  narrow.upper_deg[4] = 20;
  Joints q2;
  q2 << 0, -90, 90, 0, 60, 0;
  const Pose T2 = forward_kinematics(r, q2);
  EXPECT_TRUE(inverse_kinematics(narrow, T2).empty());
  const std::string why = unreachable_reason(narrow, T2);
  EXPECT_EQ(why.rfind("joint limit", 0), 0u) << why;
  EXPECT_NE(why.find("joint 5"), std::string::npos) << why;
}

TEST(Jacobian, MatchesFiniteDifferencesOfFK) {
  std::mt19937_64 rng(4);
  for (const char* name : kRobots) {
    const Robot r = Robot::load(name);
    for (int n = 0; n < 200; ++n) {
      const Joints q = random_joints(r, rng);
      const auto J = geometric_jacobian(r, q);
      const double h_deg = 1e-4;
      for (int i = 0; i < 6; ++i) {
        Joints qp = q, qm = q;
        qp[i] += h_deg;
        qm[i] -= h_deg;
        const Pose Tp = forward_kinematics(r, qp), Tm = forward_kinematics(r, qm), T = forward_kinematics(r, q);
        const double h = 2 * h_deg * kDeg;
        const Eigen::Vector3d v = (Tp.topRightCorner<3, 1>() - Tm.topRightCorner<3, 1>()) / h;
        const Eigen::Matrix3d W =
            (Tp.topLeftCorner<3, 3>() - Tm.topLeftCorner<3, 3>()) / h * T.topLeftCorner<3, 3>().transpose();
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
        EXPECT_LE((v - J.block<3, 1>(0, i)).norm(), 1e-5 * (1 + v.norm())) << name << " joint " << i;
        EXPECT_LE((w - J.block<3, 1>(3, i)).norm(), 1e-7) << name << " joint " << i;
      }
    }
  }
}

// A lateral offset b != 0 and both a1, a2 non-zero (no shipped robot has b != 0).
TEST(InverseKinematics, RoundTripWithLateralOffset) {
  const Robot r = parse_robot_json(R"({"name": "synthetic", "opw": {"a1": 50, "a2": -40, "b": 60, "c1": 350,
      "c2": 400, "c3": 380, "c4": 90}, "offsets_deg": [5, -90, 10, 0, 0, 0], "signs": [1, -1, 1, 1, -1, 1],
      "joint_lower_deg": [-180, -180, -180, -180, -180, -180], "joint_upper_deg": [180, 180, 180, 180, 180, 180]})",
                                   "synthetic.json");
  std::mt19937_64 rng(6);
  for (int n = 0; n < 2000; ++n) {
    const Joints q = random_joints(r, rng);
    const Pose T = forward_kinematics(r, q);
    EXPECT_LE((T - chain_fk(r, q)).cwiseAbs().maxCoeff(), 1e-9);
    double best = 1e300;
    for (const auto& s : inverse_kinematics(r, T)) {
      best = std::min(best, (s.q_deg - q).cwiseAbs().maxCoeff());
      EXPECT_LE((forward_kinematics(r, s.q_deg) - T).cwiseAbs().maxCoeff(), 1e-6);
    }
    EXPECT_LE(best, 1e-6);
  }
}

// At the hand singularity (theta5 = 0) only theta4 + theta6 is defined: the solutions must still
// reproduce the pose.
TEST(InverseKinematics, WristSingularityStillReproducesThePose) {
  const Robot r = Robot::load("kuka-kr6-r700");
  Joints q;
  q << 20, -70, 50, 30, 0, 40;
  const Pose T = forward_kinematics(r, q);
  const auto sols = inverse_kinematics(r, T);
  ASSERT_FALSE(sols.empty());
  for (const auto& s : sols) EXPECT_LE((forward_kinematics(r, s.q_deg) - T).cwiseAbs().maxCoeff(), 1e-6);
}
