// LocalOptim, the agreement and GroupOptim never touch the heap, with the
// Euler loop and with the fast solver: an allocation counter sees none and
// Eigen's runtime no-malloc guard (live: built without NDEBUG) stays silent,
// after one warm-up call. Built once per scalar and model (COOP_NO_HEAP_SCALAR,
// COOP_NO_HEAP_MODEL, suite COOP_NO_HEAP_SUITE), so the slow guarded builds
// run in parallel.
#include <gtest/gtest.h>

#include "coop/planner.hpp"
#include "support/allocation_counter.hpp"
#include "support/paper_scenario.hpp"

namespace coop {
namespace {

#ifdef NDEBUG
#error "this test needs Eigen's asserts: build it without NDEBUG"
#endif
#if !defined(COOP_NO_HEAP_SCALAR) || !defined(COOP_NO_HEAP_MODEL) || !defined(COOP_NO_HEAP_SUITE)
#error "define COOP_NO_HEAP_SCALAR (double or float), COOP_NO_HEAP_MODEL and COOP_NO_HEAP_SUITE"
#endif
using TestScalar = COOP_NO_HEAP_SCALAR;
using TestModel = COOP_NO_HEAP_MODEL;

template <typename Scalar, typename Model>
void expectNoAllocations(Solver solver) {
  test::PaperScenario<Scalar, Model> s;
  Params<Scalar, Model> params = paperParams<Scalar, Model>();
  params.T_itr = Scalar(0.5);  // shorter horizon: same code path, quicker in the debug build
  params.solver = solver;
  if (solver == Solver::kFast) params.obstacle_law = ObstacleLaw::kSmooth;  // what kFast needs
  PlannerWorkspace<Scalar, Model> ws;
  ObstacleSet<Scalar> obstacles;
  (void)obstacles.push(Obstacle<Scalar>::point(s.poiWorld(0, s.q_ready, Poi::kElbow) +
                                               Vec3<Scalar>(Scalar(0.1), Scalar(0), Scalar(0.1))));
  (void)obstacles.push(
      Obstacle<Scalar>::line(s.poiWorld(0, s.q_ready, Poi::kWrist), Vec3<Scalar>::UnitY()));
  LocalResult<Scalar, Model> l0;
  LocalResult<Scalar, Model> l1;
  GroupResult<Scalar, Model> g0;
  Transform<Scalar> agreed;
  auto cycle = [&]() {
    EXPECT_EQ(localOptim(s.robots[0], params, ws, s.q_ready, s.w_T_obj, obstacles, l0),
              Status::kOk);
    EXPECT_EQ(localOptim(s.robots[1], params, ws, s.q_ready, s.w_T_obj, obstacles, l1),
              Status::kOk);
    PoseSet<Scalar, kMaxRobots> proposals;
    EXPECT_EQ(proposals.push(l0.w_T_obj_d0), Status::kOk);
    EXPECT_EQ(proposals.push(l1.w_T_obj_d0), Status::kOk);
    EXPECT_EQ(agreeOnObjectPose(proposals, agreed), Status::kOk);
    EXPECT_EQ(groupOptim(s.robots[0], params, ws, s.q_ready, agreed, obstacles, g0), Status::kOk);
  };
  cycle();  // warm-up
  Eigen::internal::set_is_malloc_allowed(false);
  test::AllocationScope scope;
  cycle();
  const std::size_t allocations = scope.count();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(g0.q_d.allFinite());  // NaN-initialised scratch would show up here
  EXPECT_TRUE(l0.q_d0.allFinite());
}

TEST(COOP_NO_HEAP_SUITE, EulerCycleMakesNoAllocation) {
  expectNoAllocations<TestScalar, TestModel>(Solver::kEuler);
}
TEST(COOP_NO_HEAP_SUITE, FastSolverCycleMakesNoAllocation) {
  expectNoAllocations<TestScalar, TestModel>(Solver::kFast);
}

}  // namespace
}  // namespace coop
