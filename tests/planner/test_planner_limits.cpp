// Every planner output of every model (LocalOptim's q_d0, GroupOptim's q_d,
// with the Euler loop and the fast solver) is finite and inside the model's
// position limits, from random starts (many of them on or just past a limit),
// random goals and random obstacles around the arm.
#include <gtest/gtest.h>

#include <random>

#include "coop/planner.hpp"
#include "support/models.hpp"
#include "support/paper_scenario.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

constexpr int kStarts = 100;
// How far past a limit a measured start may lie (inside Params::q_tolerance).
constexpr double kPastLimit = 0.004;

template <typename Model>
JointVector<double, Model> startOnOrNearLimits(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  JointVector<double, Model> q = test::randomJoints<Model>(rng);
  for (int i = 0; i < Model::kDof; ++i) {
    const auto k = std::size_t(i);
    const double x = u(rng);
    if (x < 0.25) q(i) = Model::kQMin[k] + kPastLimit * (u(rng) - 0.5);
    if (x > 0.75) q(i) = Model::kQMax[k] + kPastLimit * (u(rng) - 0.5);
  }
  return q;
}

/// `pose` moved by up to 0.2 m per axis and turned by up to 0.4 rad.
Transform<double> randomlyMoved(const Transform<double>& pose, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Transform<double> moved = pose;
  moved.p += 0.2 * Vec3<double>(u(rng), u(rng), u(rng));
  moved.R =
      expSO3(Vec3<double>(0.4 / std::sqrt(3.0) * Vec3<double>(u(rng), u(rng), u(rng)))) * pose.R;
  return moved;
}

/// Up to four points and lines within 0.25 m of random POIs of the arm at q.
template <typename Model>
ObstacleSet<double> randomObstacles(const test::PaperScenario<double, Model>& s,
                                    const JointVector<double, Model>& q, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> count(0, 4);
  std::uniform_int_distribution<int> poi(0, kPoiCount - 1);
  ObstacleSet<double> obstacles;
  for (int n = count(rng); n > 0; --n) {
    const Vec3<double> at = s.poiWorld(0, q, kAllPois[std::size_t(poi(rng))]) +
                            0.25 / std::sqrt(3.0) * Vec3<double>(u(rng), u(rng), u(rng));
    const Vec3<double> direction = Vec3<double>(u(rng), u(rng), u(rng)).normalized();
    EXPECT_EQ(obstacles.push(n % 2 == 0 ? Obstacle<double>::point(at)
                                        : Obstacle<double>::line(at, direction)),
              Status::kOk);
  }
  return obstacles;
}

template <typename Model>
void expectInsideLimits(const JointVector<double, Model>& q, const char* what, int start) {
  ASSERT_TRUE(q.allFinite()) << what << ", start " << start;
  for (int i = 0; i < Model::kDof; ++i) {
    EXPECT_GE(q(i), Model::kQMin[std::size_t(i)]) << what << ", start " << start << ", joint " << i;
    EXPECT_LE(q(i), Model::kQMax[std::size_t(i)]) << what << ", start " << start << ", joint " << i;
  }
}

template <typename Model>
void expectOutputsInsideLimits(Solver solver, unsigned seed) {
  const test::PaperScenario<double, Model> s;
  Params<double, Model> params = paperParams<double, Model>();
  params.solver = solver;
  if (solver == Solver::kFast) params.obstacle_law = ObstacleLaw::kSmooth;  // what kFast needs
  PlannerWorkspace<double, Model> ws;
  std::mt19937 rng(seed);
  int limit_reports = 0;
  for (int n = 0; n < kStarts; ++n) {
    const JointVector<double, Model> q = startOnOrNearLimits<Model>(rng);
    const Transform<double> goal = randomlyMoved(s.w_T_obj, rng);
    const ObstacleSet<double> obstacles = randomObstacles(s, q, rng);
    LocalResult<double, Model> local;
    ASSERT_EQ(localOptim(s.robots[0], params, ws, q, goal, obstacles, local), Status::kOk);
    expectInsideLimits<Model>(local.q_d0, "LocalOptim", n);
    // The agreement differs from the robot's own proposal, as a team mate's would make it.
    const Transform<double> agreed = randomlyMoved(local.w_T_obj_d0, rng);
    GroupResult<double, Model> group;
    ASSERT_EQ(groupOptim(s.robots[0], params, ws, q, agreed, obstacles, group), Status::kOk);
    expectInsideLimits<Model>(group.q_d, "GroupOptim", n);
    EXPECT_TRUE(group.w_T_obj.p.allFinite()) << "start " << n;
    limit_reports += local.limit_active ? 1 : 0;
  }
  EXPECT_GT(limit_reports, kStarts / 2);  // the starts do test the limits
}

template <typename Model>
class PlannerLimits : public ::testing::Test {};
TYPED_TEST_SUITE(PlannerLimits, test::AllModels, test::ModelName);

TYPED_TEST(PlannerLimits, EulerOutputsStayInsideTheModelsLimits) {
  expectOutputsInsideLimits<TypeParam>(Solver::kEuler, 23);
}

TYPED_TEST(PlannerLimits, FastSolverOutputsStayInsideTheModelsLimits) {
  expectOutputsInsideLimits<TypeParam>(Solver::kFast, 29);
}

}  // namespace
}  // namespace coop
