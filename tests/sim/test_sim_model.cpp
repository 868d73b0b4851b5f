// The generated MuJoCo model against the kinematics library, and the grasp
// wrenches against the object's statics.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "coop/planner/paper_setup.hpp"
#include "internal_load.hpp"
#include "support/random_joints.hpp"
#include "team_model.hpp"
#include "world.hpp"

namespace coop::sim {
namespace {

std::string writeModel(const TeamLayout& layout, const std::string& name) {
  const std::string path = testing::TempDir() + "/" + name + std::to_string(::getpid()) + ".xml";
  std::ofstream(path) << teamMjcf(layout);
  return path;
}

TEST(SimModel, SitesAtThePoisMatchForwardKinematicsAtRandomJoints) {
  const TeamLayout layout = paperLayout(ObjectKind::kStud);
  World world(writeModel(layout, "fk"), layout);
  std::mt19937 rng(5);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    for (int r = 0; r < 2; ++r) {
      const JointVector<double> q = test::randomJoints(rng);
      world.placeArm(r, q);
      KinematicsData<double> kin;
      forwardKinematics(kin, q);
      const RobotSetup<double>& robot = layout.robots[static_cast<std::size_t>(r)];
      for (const Poi p : kAllPois) {
        const Vec3<double> expected = robot.w_T_b.act(poiPosition(kin, robot.ee_T_obj, p));
        worst = std::max(worst, (world.poi(r, p) - expected).norm());
      }
      const Transform<double> tcp = robot.w_T_b * kin.tcp;
      worst = std::max(worst, (world.tcp(r).R - tcp.R).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(SimModel, RefusedModelFileIsAClearError) {
  const std::string path = testing::TempDir() + "/broken" + std::to_string(::getpid()) + ".xml";
  std::ofstream(path)
      << "<mujoco><worldbody><body><geom type='nonsense'/></body></worldbody></mujoco>";
  const TeamLayout layout = paperLayout(ObjectKind::kStud);
  try {
    World world(path, layout);
    FAIL() << "a broken model loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo refused the model"), std::string::npos)
        << e.what();
  }
}

TEST(SimModel, GraspWrenchesCarryTheStudsWeightAndBalanceItsMoments) {
  // Arms held at the ready pose by stiff PD torques plus their own bias forces.
  const TeamLayout layout = paperLayout(ObjectKind::kStud);
  World world(writeModel(layout, "statics"), layout);
  const JointVector<double> q0 = layout.q_start;
  for (int step = 0; step < 3000; ++step) {
    world.stepBegin();
    for (int r = 0; r < 2; ++r)
      world.setTorque(r, JointVector<double>(600.0 * (q0 - world.q(r)) - 50.0 * world.qdot(r) +
                                             world.armBias(r)));
    world.stepEnd();
  }
  const Wrench w1 = world.graspWrench(0);
  const Wrench w2 = world.graspWrench(1);
  const double weight = layout.stud.mass * 9.81;
  // Sum of forces: the weight, upwards.
  const Vec3<double> sum = w1.force + w2.force;
  EXPECT_NEAR(sum.z(), weight, 0.01 * weight);
  EXPECT_NEAR(sum.x(), 0.0, 0.01 * weight);
  EXPECT_NEAR(sum.y(), 0.0, 0.01 * weight);
  // Sum of moments about the centre of mass vanishes.
  const Vec3<double> c = world.objectRoot().p;
  const Vec3<double> m =
      w1.moment + w2.moment + (w1.at - c).cross(w1.force) + (w2.at - c).cross(w2.force);
  EXPECT_LT(m.norm(), 0.01 * weight * 0.2) << m.transpose();
  // Each hand carries about half of it.
  EXPECT_NEAR(w1.force.z(), weight / 2, 0.05 * weight);
}

TEST(SimModel, InternalLoadSeparatesTensionAndMomentFromTheCarriedLoad) {
  Wrench a, b;
  a.at = Vec3<double>(0.3, 0, 0.5);
  b.at = Vec3<double>(0.7, 0, 0.5);
  // Pulling apart with 12 N, carrying 4 N of weight, twisting about y with 2 Nm.
  a.force = Vec3<double>(-12, 0, 2);
  b.force = Vec3<double>(12, 0, 2);
  a.moment = Vec3<double>(0, 2, 0);
  b.moment = Vec3<double>(0, -2, 0);
  const InternalLoad l = internalLoad(a, b, Mat3<double>::Identity());
  EXPECT_DOUBLE_EQ(l.tension, 12.0);
  EXPECT_DOUBLE_EQ(l.moment.y(), 2.0);
  // Squeezing is negative; the moment is reported in the object frame.
  a.force.x() = 5;
  b.force.x() = -5;
  const InternalLoad s = internalLoad(a, b, rotZ<double>(3.14159265358979323846 / 2));
  EXPECT_DOUBLE_EQ(s.tension, -5.0);
  EXPECT_NEAR(s.moment.x(), 2.0, 1e-12);  // world y is the rotated frame's x
}

}  // namespace
}  // namespace coop::sim
