// Bad input gets an error status and leaves the output exactly as it was.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "coop/planner.hpp"
#include "support/paper_scenario.hpp"

namespace coop {
namespace {

using test::PaperScenario;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Inputs {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  JointVector<double> q = s.q_ready;
  Transform<double> pose = s.w_T_obj;
  ObstacleSet<double> obstacles;
  RobotSetup<double> robot = s.robots[0];
};

// A bit pattern no planner writes, with valid values in the bool members (a
// 0x5a byte is no bool, and the sanitizer build checks every bool it loads).
void setFlags(LocalResult<double>& r) {
  r.limit_active = true;
  r.clamped = true;
}
void setFlags(GroupResult<double>& r) {
  r.limit_active = true;
  r.clamped = true;
  r.damped = true;
}

template <typename Result>
Result sentinel() {
  Result r;
  std::memset(static_cast<void*>(&r), 0x5a, sizeof r);
  setFlags(r);
  return r;
}

template <typename Result>
bool untouched(const Result& r) {
  const Result ref = sentinel<Result>();
  return std::memcmp(static_cast<const void*>(&r), static_cast<const void*>(&ref), sizeof r) == 0;
}

void expectRejected(const Inputs& in, Status expected) {
  PlannerWorkspace<double> ws;
  LocalResult<double> local = sentinel<LocalResult<double>>();
  GroupResult<double> group = sentinel<GroupResult<double>>();
  EXPECT_EQ(localOptim(in.robot, in.params, ws, in.q, in.pose, in.obstacles, local), expected);
  EXPECT_EQ(groupOptim(in.robot, in.params, ws, in.q, in.pose, in.obstacles, group), expected);
  EXPECT_TRUE(untouched(local));
  EXPECT_TRUE(untouched(group));
}

TEST(PlannerInputs, ValidInputIsAccepted) {
  Inputs in;
  PlannerWorkspace<double> ws;
  LocalResult<double> local;
  EXPECT_EQ(localOptim(in.robot, in.params, ws, in.q, in.pose, in.obstacles, local), Status::kOk);
}

TEST(PlannerInputs, NonFiniteJointsAreRejected) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    Inputs in;
    in.q(3) = bad;
    expectRejected(in, Status::kNonFinite);
  }
}

TEST(PlannerInputs, JointsOutsideTheLimitsAreRejected) {
  Inputs in;
  in.q(3) = PandaModel::kQMax[3] + 0.05;
  expectRejected(in, Status::kOutOfRange);
}

TEST(PlannerInputs, JointsJustOutsideTheLimitsAreClampedInside) {
  Inputs in;
  in.q(0) = PandaModel::kQMax[0] + 0.005;  // within q_tolerance (0.01 rad)
  PlannerWorkspace<double> ws;
  LocalResult<double> local;
  ASSERT_EQ(localOptim(in.robot, in.params, ws, in.q, in.pose, in.obstacles, local), Status::kOk);
  EXPECT_LE(local.q_d0(0), PandaModel::kQMax[0]);
  EXPECT_TRUE(local.limit_active);
}

TEST(PlannerInputs, NonFiniteOrInvalidPosesAreRejected) {
  Inputs a;
  a.pose.p.y() = kNaN;
  expectRejected(a, Status::kNonFinite);
  Inputs b;
  b.pose.R(0, 0) = 2.0;  // not a rotation
  expectRejected(b, Status::kInvalidArgument);
  Inputs c;
  c.robot.w_T_b.p.x() = kInf;
  expectRejected(c, Status::kNonFinite);
  Inputs d;
  d.robot.ee_T_obj.R = -d.robot.ee_T_obj.R;  // a reflection
  expectRejected(d, Status::kInvalidArgument);
}

TEST(PlannerInputs, BadObstaclesAreRejected) {
  Inputs a;
  ASSERT_EQ(a.obstacles.push(Obstacle<double>::point(Vec3<double>(kNaN, 0, 0))), Status::kOk);
  expectRejected(a, Status::kNonFinite);
  Inputs b;
  Obstacle<double> line = Obstacle<double>::line(Vec3<double>(0.4, 0, 0.4), Vec3<double>::UnitY());
  line.dir = Vec3<double>(0.0, 2.0, 0.0);  // not a unit direction
  ASSERT_EQ(b.obstacles.push(line), Status::kOk);
  expectRejected(b, Status::kInvalidArgument);
  Inputs c;
  c.obstacles.size = kMaxObstacles + 1;  // a corrupted set
  expectRejected(c, Status::kCapacityExceeded);
}

TEST(PlannerInputs, BadParametersAreRejected) {
  {
    Inputs in;
    in.params.dt_itr = 0.0;
    expectRejected(in, Status::kInvalidArgument);
  }
  {
    Inputs in;
    in.params.dt_itr = -0.01;
    expectRejected(in, Status::kInvalidArgument);
  }
  {
    Inputs in;
    in.params.W3(2, 2) = -1.0;
    expectRejected(in, Status::kNotPositiveDefinite);
  }
  {
    Inputs in;
    in.params.W_obs(0, 1) = 5.0;  // not symmetric
    expectRejected(in, Status::kNotPositiveDefinite);
  }
  {
    Inputs in;
    in.params.W1.setZero();
    expectRejected(in, Status::kNotPositiveDefinite);
  }
  {
    Inputs in;
    in.params.K_trp(0, 0) = kNaN;
    expectRejected(in, Status::kNonFinite);
  }
  {
    Inputs in;
    in.params.r_obs = 0.0;
    expectRejected(in, Status::kInvalidArgument);
  }
  {
    Inputs in;
    in.params.T_itr = 1e9;  // more steps than the planner's bound
    expectRejected(in, Status::kInvalidArgument);
  }
}

}  // namespace
}  // namespace coop
