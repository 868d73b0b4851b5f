// The generated MuJoCo model against the kinematics library, and the grasp
// wrenches against the object's statics.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "arm_traits.hpp"
#include "coop/planner/paper_setup.hpp"
#include "internal_load.hpp"
#include "sim_error.hpp"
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

/// Robot r (of this model) placed at random q: its sites' distance to forward kinematics.
template <typename Model>
double siteError(World& world, const TeamLayout& layout, int r, std::mt19937& rng) {
  const JointVector<double, Model> q = test::randomJoints<Model>(rng);
  world.placeArm(r, q);
  KinematicsData<double, Model> kin;
  forwardKinematics(kin, q);
  const RobotSetup<double>& robot = layout.robots[static_cast<std::size_t>(r)];
  double worst = 0.0;
  for (const Poi p : kAllPois) {
    const Vec3<double> expected = robot.w_T_b.act(poiPosition(kin, robot.ee_T_obj, p));
    worst = std::max(worst, (world.poi(r, p) - expected).norm());
  }
  const Transform<double> tcp = robot.w_T_b * kin.tcp;
  return std::max(worst, (world.tcp(r).R - tcp.R).cwiseAbs().maxCoeff());
}

double teamSiteError(const std::vector<ArmModel>& team, const std::string& name) {
  const TeamLayout layout = teamLayout(team, ObjectKind::kStud);
  World world(writeModel(layout, name), layout);
  std::mt19937 rng(5);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    for (int r = 0; r < static_cast<int>(team.size()); ++r) {
      worst = std::max(worst, team[static_cast<std::size_t>(r)] == ArmModel::kIiwa14
                                  ? siteError<Iiwa14Model>(world, layout, r, rng)
                                  : siteError<PandaModel>(world, layout, r, rng));
    }
  }
  return worst;
}

TEST(SimModel, SitesAtThePoisMatchForwardKinematicsAtRandomJoints) {
  EXPECT_LT(teamSiteError({ArmModel::kPanda, ArmModel::kPanda}, "fk"), 1e-6);
}

TEST(SimModel, IiwaSitesAtThePoisMatchItsForwardKinematicsAtRandomJoints) {
  EXPECT_LT(teamSiteError({ArmModel::kPanda, ArmModel::kPanda, ArmModel::kIiwa14}, "fk3"), 1e-6);
}

TEST(SimModel, PaperLayoutIsTheTwoPandaTeamOfPaperTeam) {
  std::array<RobotSetup<double>, 2> robots{};
  Transform<double> w_T_obj;
  paperTeam<double>(2, robots, w_T_obj);
  const TeamLayout layout = paperLayout(ObjectKind::kStud);
  ASSERT_EQ(layout.robots.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(layout.models[r], ArmModel::kPanda);
    EXPECT_EQ(layout.robots[r].w_T_b.p, robots[r].w_T_b.p);  // bit for bit
    EXPECT_EQ(layout.robots[r].w_T_b.R, robots[r].w_T_b.R);
    EXPECT_EQ(layout.robots[r].ee_T_obj.p, robots[r].ee_T_obj.p);
    EXPECT_EQ(layout.robots[r].ee_T_obj.R, robots[r].ee_T_obj.R);
  }
  EXPECT_EQ(layout.w_T_obj.p, w_T_obj.p);
}

TEST(SimModel, MixedTeamGraspsTheObjectWhereThePandasWouldAtEachArmsReadyPose) {
  const TeamLayout pandas = paperLayout(ObjectKind::kStud);
  const TeamLayout mixed = teamLayout({ArmModel::kPanda, ArmModel::kIiwa14}, ObjectKind::kStud);
  EXPECT_EQ(mixed.w_T_obj.p, pandas.w_T_obj.p);
  for (std::size_t r = 0; r < 2; ++r) {
    const Vec3<double> tcp_p = (pandas.robots[r].w_T_b * startTcp(pandas, r)).p;
    const Transform<double> tcp_m = mixed.robots[r].w_T_b * startTcp(mixed, r);
    EXPECT_LT((tcp_m.p - tcp_p).norm(), 1e-12);
    // Its grasp puts the object where the team holds it.
    const Transform<double> obj = tcp_m * mixed.robots[r].ee_T_obj;
    EXPECT_LT((obj.p - mixed.w_T_obj.p).norm(), 1e-12);
    EXPECT_LT((obj.R - mixed.w_T_obj.R).cwiseAbs().maxCoeff(), 1e-12);
  }
  // The iiwa reaches further: its base stands further out, facing the object.
  EXPECT_GT(mixed.robots[1].w_T_b.p.x(), pandas.robots[1].w_T_b.p.x() + 0.2);
  EXPECT_LT(std::abs(mixed.robots[1].w_T_b.p.z()), 0.005);
}

TEST(SimModel, UnknownRobotModelsAndBadTeamSizesAreClearErrors) {
  EXPECT_EQ(parseTeam("panda,iiwa14"),
            (std::vector<ArmModel>{ArmModel::kPanda, ArmModel::kIiwa14}));
  for (const char* bad : {"panda,ur5", "panda", "", "panda,,iiwa14", "Panda,iiwa14"}) {
    try {
      (void)parseTeam(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const SimError& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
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

/// Arms held at their start poses by stiff PD torques plus their own bias forces, 3 s.
void holdStill(World& world, const TeamLayout& layout) {
  for (int step = 0; step < 3000; ++step) {
    world.stepBegin();
    for (int r = 0; r < world.robotCount(); ++r) {
      const JointVector<double>& q0 = layout.q_start[static_cast<std::size_t>(r)];
      world.setTorque(r, JointVector<double>(600.0 * (q0 - world.q(r)) - 50.0 * world.qdot(r) +
                                             world.armBias(r)));
    }
    world.stepEnd();
  }
}

TEST(SimModel, GraspWrenchesCarryTheStudsWeightAndBalanceItsMoments) {
  // Arms held at the ready pose by stiff PD torques plus their own bias forces.
  const TeamLayout layout = paperLayout(ObjectKind::kStud);
  World world(writeModel(layout, "statics"), layout);
  holdStill(world, layout);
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

TEST(SimModel, MixedTeamsGraspWrenchesCarryTheStudsWeightAndBalanceItsMoments) {
  for (const auto& team :
       {std::vector<ArmModel>{ArmModel::kPanda, ArmModel::kIiwa14},
        std::vector<ArmModel>{ArmModel::kPanda, ArmModel::kPanda, ArmModel::kIiwa14}}) {
    const TeamLayout layout = teamLayout(team, ObjectKind::kStud);
    World world(writeModel(layout, "mixed" + std::to_string(team.size())), layout);
    holdStill(world, layout);
    const int object = mj_name2id(world.model(), mjOBJ_BODY, "object");
    const double weight = world.model()->body_mass[object] * 9.81;
    Vec3<double> sum = Vec3<double>::Zero();
    Vec3<double> moment = Vec3<double>::Zero();
    const Vec3<double> c = world.objectRoot().p;
    for (int r = 0; r < world.robotCount(); ++r) {
      const Wrench w = world.graspWrench(r);
      sum += w.force;
      moment += w.moment + (w.at - c).cross(w.force);
    }
    EXPECT_NEAR(sum.z(), weight, 0.01 * weight) << teamName(team);
    EXPECT_NEAR(sum.x(), 0.0, 0.01 * weight);
    EXPECT_NEAR(sum.y(), 0.0, 0.01 * weight);
    EXPECT_LT(moment.norm(), 0.01 * weight * 0.2) << moment.transpose();
    if (team.size() == 2) {
      EXPECT_DOUBLE_EQ(weight, layout.stud.mass * 9.81);  // the stud itself
    }
  }
}

/// Gravity torques by hand: joint j holds the weight of every link beyond it
/// (and the gripper), tau_j = -z_j . sum_k (c_k - o_j) x (m_k g), with the
/// frames from the kinematics library and the COMs from the inertial table.
template <typename Model>
JointVector<double> handGravityTorque(const Transform<double>& w_T_b,
                                      const JointVector<double, Model>& q) {
  KinematicsData<double, Model> kin;
  forwardKinematics(kin, q);
  const Vec3<double> g(0, 0, -9.81);
  std::array<Vec3<double>, 8> com{};
  std::array<double, 8> mass{};
  for (std::size_t k = 0; k < 7; ++k) {
    const LinkInertial& l = ArmTraits<Model>::kLinks[k];
    com[k] = w_T_b.act(kin.frames[k + 1].act(Vec3<double>(l.com[0], l.com[1], l.com[2])));
    mass[k] = l.mass;
  }
  const LinkInertial& hand = ArmTraits<Model>::kHand;
  com[7] = w_T_b.act(kin.flange.act(Vec3<double>(hand.com[0], hand.com[1], hand.com[2])));
  mass[7] = hand.mass;
  JointVector<double> tau = JointVector<double>::Zero();
  for (int j = 0; j < 7; ++j) {
    const Transform<double> frame = w_T_b * kin.frames[static_cast<std::size_t>(j) + 1];
    for (std::size_t k = static_cast<std::size_t>(j); k < 8; ++k)
      tau(j) -= frame.R.col(2).dot((com[k] - frame.p).cross(mass[k] * g));
  }
  return tau;
}

TEST(SimModel, IiwaGravityTorquesMatchAHandComputationFromItsInertials) {
  const TeamLayout layout = teamLayout({ArmModel::kPanda, ArmModel::kIiwa14}, ObjectKind::kNone);
  World world(writeModel(layout, "gravity"), layout);
  std::mt19937 rng(11);
  double worst = 0.0;
  double largest = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector<double, Iiwa14Model> q = test::randomJoints<Iiwa14Model>(rng);
    world.placeArm(1, q);
    world.stepBegin();  // the bias forces at rest: gravity alone
    const JointVector<double> expected = handGravityTorque<Iiwa14Model>(layout.robots[1].w_T_b, q);
    worst = std::max(worst, (world.armBias(1) - expected).cwiseAbs().maxCoeff());
    largest = std::max(largest, expected.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9 * largest + 1e-9);
  EXPECT_GT(largest, 50.0);  // the shoulder holds tens of Nm: the arm has its weight
  // The arm stretched horizontally (A2 = 90 deg): A2 holds every link's and
  // the gripper's weight times its reach, about 20 kg at half a metre.
  JointVector<double, Iiwa14Model> q = JointVector<double, Iiwa14Model>::Zero();
  q(1) = Iiwa14Model::kPi / 2;
  world.placeArm(1, q);
  world.stepBegin();
  double moment = 0.0;
  KinematicsData<double, Iiwa14Model> kin;
  forwardKinematics(kin, q);
  for (std::size_t k = 1; k < 7; ++k) {
    const LinkInertial& l = kIiwa14Links[k];
    const Vec3<double> c = kin.frames[k + 1].act(Vec3<double>(l.com[0], l.com[1], l.com[2]));
    moment += l.mass * 9.81 * std::abs(c.x() - kin.frames[2].p.x());  // A2 is along y
  }
  moment += kIiwa14Gripper.mass * 9.81 * (0.42 + 0.40 + 0.126 + 0.06);
  EXPECT_NEAR(std::abs(world.armBias(1)(1)), moment, 0.02 * moment);
}

}  // namespace
}  // namespace coop::sim
