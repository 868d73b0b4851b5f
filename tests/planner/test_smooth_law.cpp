// With the smooth obstacle law the planner's reference depends continuously on
// the obstacle position: moving the obstacle by 1 mm moves the reference by far
// less than with the paper's switched law (Eq. 5-6), which chatters at the
// reaction sphere and never settles.
#include <gtest/gtest.h>

#include "coop/planner.hpp"
#include "support/paper_scenario.hpp"

namespace coop {
namespace {

using test::PaperScenario;

// The paper's pipeline (LocalOptim, agreement, GroupOptim) for both robots;
// returns the references q_d.
std::array<JointVector<double>, 2> references(const PaperScenario<>& s, const Params<double>& p,
                                              const Vec3<double>& obstacle) {
  PlannerWorkspace<double> ws;
  ObstacleSet<double> obstacles;
  EXPECT_EQ(obstacles.push(Obstacle<double>::point(obstacle)), Status::kOk);
  PoseSet<double, kMaxRobots> proposals;
  for (int r = 0; r < 2; ++r) {
    LocalResult<double> local;
    EXPECT_EQ(localOptim(s.robots[std::size_t(r)], p, ws, s.q_ready, s.w_T_obj, obstacles, local),
              Status::kOk);
    EXPECT_EQ(proposals.push(local.w_T_obj_d0), Status::kOk);
  }
  Transform<double> agreed;
  EXPECT_EQ(agreeOnObjectPose(proposals, agreed), Status::kOk);
  std::array<JointVector<double>, 2> q_d;
  for (int r = 0; r < 2; ++r) {
    GroupResult<double> group;
    EXPECT_EQ(groupOptim(s.robots[std::size_t(r)], p, ws, s.q_ready, agreed, obstacles, group),
              Status::kOk);
    q_d[std::size_t(r)] = group.q_d;
  }
  return q_d;
}

double referenceMove(const PaperScenario<>& s, const Params<double>& p, const Vec3<double>& at) {
  const auto a = references(s, p, at);
  const auto b = references(s, p, at + Vec3<double>(0.001, 0.0, 0.0));
  return std::max((a[0] - b[0]).cwiseAbs().maxCoeff(), (a[1] - b[1]).cwiseAbs().maxCoeff());
}

// Measured (coop-convergence, this scenario): paper law 0.021 rad, smooth law
// 0.0017 rad for 1 mm of obstacle motion.
TEST(SmoothLaw, OneMillimetreOfObstacleMotionMovesTheReferenceLittle) {
  PaperScenario<> s;
  const Vec3<double> obstacle =
      s.poiWorld(0, s.q_ready, Poi::kWrist) + Vec3<double>(0.05, 0.0, 0.10);
  Params<double> paper = paperParams<double>();
  Params<double> smooth = paperParams<double>();
  smooth.obstacle_law = ObstacleLaw::kSmooth;
  const double paper_move = referenceMove(s, paper, obstacle);
  const double smooth_move = referenceMove(s, smooth, obstacle);
  std::printf(
      "1 mm obstacle motion moves the reference by %.4g rad (paper law), %.4g rad (smooth)\n",
      paper_move, smooth_move);
  RecordProperty("paper_law_move_rad", std::to_string(paper_move));
  RecordProperty("smooth_law_move_rad", std::to_string(smooth_move));
  EXPECT_LT(smooth_move, 3e-3);
  EXPECT_LT(smooth_move, 0.25 * paper_move);
}

// Continuity: over a sweep of 1 mm steps across the reaction sphere the
// smooth law's reference never jumps; the step-to-step change stays bounded.
TEST(SmoothLaw, TheReferenceChangesContinuouslyAcrossTheReactionSphere) {
  PaperScenario<> s;
  Params<double> smooth = paperParams<double>();
  smooth.obstacle_law = ObstacleLaw::kSmooth;
  smooth.T_itr = 20.0;  // long enough for the smooth law to settle here
  const Vec3<double> wrist = s.poiWorld(0, s.q_ready, Poi::kWrist);
  double worst = 0.0;
  auto previous = references(s, smooth, wrist + Vec3<double>(0.0, 0.0, 0.26));
  for (int k = 1; k <= 20; ++k) {
    const auto now = references(s, smooth, wrist + Vec3<double>(0.0, 0.0, 0.26 + 0.001 * k));
    worst = std::max(worst, (now[0] - previous[0]).cwiseAbs().maxCoeff());
    previous = now;
  }
  std::printf("largest reference change per mm across the sphere (smooth law): %.4g rad\n", worst);
  EXPECT_LT(worst, 5e-3);
}

}  // namespace
}  // namespace coop
