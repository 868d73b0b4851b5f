// The self-motion rate limit (self_motion_limit.hpp): a reference that swings
// the arm along its self-motion faster than the limit is slowed to it, joint
// by joint, while its object pose stays the reference's own to rounding; a
// step inside the limit, or with the limit off, is left bit for bit; the
// result is inside the position limits. For every model.
#include <gtest/gtest.h>

#include <random>

#include "coop/planner.hpp"
#include "coop/planner/self_motion_limit.hpp"
#include "support/models.hpp"
#include "support/random_joints.hpp"
#include "support/self_motion.hpp"

namespace coop {
namespace {

template <typename Model>
class SelfMotionLimitTest : public ::testing::Test {
 protected:
  using Q = JointVector<double, Model>;

  SelfMotionLimitTest() {
    robot_.ee_T_obj.p = Vec3<double>(0.0, 0.0, 0.05);  // w_T_b: the identity
    detail::prepare(params_, robot_, ObstacleSet<double, kMaxObstacles>{}, ws_);
  }

  /// The joint step each joint may take along the self-motion per reference.
  double allowed(int joint) const {
    return params_.self_motion_rate * Model::kQdotMax[std::size_t(joint)] *
           params_.reference_period;
  }

  /// From q_prev, `angle` rad along a random self-motion direction (back on
  /// q_prev's object pose) plus a random object move of `move` m / rad.
  Q swungReference(const Q& q_prev, double angle, double move, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Q e;
    for (int i = 0; i < Model::kDof; ++i) e(i) = u(rng);
    const Q n = test::nullSpacePart<Model>(robot_, q_prev, e);
    const Transform<double> pose = test::baseObjectPose<Model>(robot_, q_prev);
    Transform<double> target = pose;
    target.p += move * Vec3<double>(u(rng), u(rng), u(rng));
    target.R = expSO3(Vec3<double>(move * Vec3<double>(u(rng), u(rng), u(rng)))) * pose.R;
    return test::projectedOnto<Model>(robot_, target,
                                      Q(q_prev + angle / n.cwiseAbs().maxCoeff() * n));
  }

  RobotSetup<double> robot_;
  Params<double, Model> params_ = paperParams<double, Model>();
  PlannerWorkspace<double, Model> ws_;
};

TYPED_TEST_SUITE(SelfMotionLimitTest, test::AllModels, test::ModelName);

TYPED_TEST(SelfMotionLimitTest, AFastSwingIsSlowedToTheLimitOnTheSameObjectPose) {
  using Model = TypeParam;
  using Joints = JointVector<double, Model>;
  std::mt19937 rng(20);
  int limited = 0;
  for (int trial = 0; trial < 50; ++trial) {
    // Away from singularities (there a 2 mm object move alone takes large
    // joint steps, and "self-motion" of a step is no longer well defined).
    Joints q_prev = test::randomJoints<Model>(rng, 0.5);
    while (test::sigmaMin<Model>(this->robot_, q_prev) < 0.1)
      q_prev = test::randomJoints<Model>(rng, 0.5);
    // A 0.3 rad swing (the simulator's iiwa: up to 0.25 rad per 10 ms) and
    // an object move of up to 2 mm / 2 mrad per axis.
    const Joints q_ref = this->swungReference(q_prev, 0.3, 0.002, rng);
    Joints q = q_ref;
    const SelfMotionLimit<double> r =
        limitSelfMotion(this->robot_, this->params_, this->ws_, q_prev, q);
    if (!r.applied) {
      EXPECT_EQ(q, q_ref) << "trial " << trial << ": a rejected limit keeps the reference";
      continue;
    }
    ++limited;
    EXPECT_LT(r.scale, 1.0);
    const Vec6<double> off = poseError(test::baseObjectPose<Model>(this->robot_, q_ref),
                                       test::baseObjectPose<Model>(this->robot_, q));
    EXPECT_LT(off.norm(), 1e-12) << "trial " << trial;
    // Along the self-motion no joint moves more than the limit allows: from
    // q_prev moved onto the reference's object pose (the object's motion), and
    // from q_prev itself (the projections add a second-order part).
    const Joints q0 = test::projectedOnto<Model>(
        this->robot_, test::baseObjectPose<Model>(this->robot_, q_ref), q_prev);
    const Joints n0 = test::nullSpacePart<Model>(this->robot_, q0, Joints(q - q0));
    const Joints n = test::nullSpacePart<Model>(this->robot_, q_prev, Joints(q - q_prev));
    for (int i = 0; i < Model::kDof; ++i) {
      EXPECT_LE(std::abs(n0(i)), 1.01 * this->allowed(i)) << "trial " << trial << " joint " << i;
      EXPECT_LE(std::abs(n(i)), 1.05 * this->allowed(i)) << "trial " << trial << " joint " << i;
    }
    for (int i = 0; i < Model::kDof; ++i) {
      EXPECT_GE(q(i), Model::kQMin[std::size_t(i)]);
      EXPECT_LE(q(i), Model::kQMax[std::size_t(i)]);
    }
  }
  EXPECT_GE(limited, 45) << "the limit rejected most swings";
}

TYPED_TEST(SelfMotionLimitTest, TheObjectsMotionIsNotSlowed) {
  using Model = TypeParam;
  using Joints = JointVector<double, Model>;
  std::mt19937 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    const Joints q_prev = test::randomJoints<Model>(rng, 0.5);
    // A 5 cm / 0.05 rad object move and no self-motion: nothing to limit,
    // however far the joints go in one reference.
    const Joints q_ref = this->swungReference(q_prev, 0.0, 0.05, rng);
    Joints q = q_ref;
    const SelfMotionLimit<double> r =
        limitSelfMotion(this->robot_, this->params_, this->ws_, q_prev, q);
    const Joints n = test::nullSpacePart<Model>(this->robot_, q_prev, Joints(q_ref - q_prev));
    bool inside = true;
    for (int i = 0; i < Model::kDof; ++i) inside = inside && std::abs(n(i)) <= this->allowed(i);
    if (inside) {
      EXPECT_FALSE(r.applied);
      EXPECT_EQ(q, q_ref);
    }
    // Either way the object pose is the reference's.
    EXPECT_LT(poseError(test::baseObjectPose<Model>(this->robot_, q_ref),
                        test::baseObjectPose<Model>(this->robot_, q))
                  .norm(),
              1e-12);
  }
}

TYPED_TEST(SelfMotionLimitTest, AStepInsideTheLimitOrWithTheLimitOffIsLeftAlone) {
  using Model = TypeParam;
  using Joints = JointVector<double, Model>;
  std::mt19937 rng(22);
  const Joints q_prev = test::randomJoints<Model>(rng, 0.5);
  const Joints small = this->swungReference(q_prev, 0.5 * this->allowed(0) * 0.5, 0.0, rng);
  Joints q = small;
  EXPECT_FALSE(limitSelfMotion(this->robot_, this->params_, this->ws_, q_prev, q).applied);
  EXPECT_EQ(q, small);

  const Joints swing = this->swungReference(q_prev, 0.3, 0.0, rng);
  this->params_.self_motion_rate = 0.0;
  q = swing;
  const SelfMotionLimit<double> off =
      limitSelfMotion(this->robot_, this->params_, this->ws_, q_prev, q);
  EXPECT_FALSE(off.applied);
  EXPECT_EQ(off.scale, 1.0);
  EXPECT_EQ(q, swing);
}

TYPED_TEST(SelfMotionLimitTest, NearThePositionLimitsTheResultStaysInside) {
  using Model = TypeParam;
  using Joints = JointVector<double, Model>;
  std::mt19937 rng(23);
  for (int trial = 0; trial < 50; ++trial) {
    Joints q_prev = test::randomJoints<Model>(rng, 0.3);
    const int j = trial % Model::kDof;
    q_prev(j) = (trial % 2 == 0 ? Model::kQMin : Model::kQMax)[std::size_t(j)] +
                (trial % 2 == 0 ? 0.002 : -0.002);
    Joints q_ref = this->swungReference(q_prev, 0.3, 0.0, rng)
                       .cwiseMax(this->ws_.q_lo)
                       .cwiseMin(this->ws_.q_hi);
    Joints q = q_ref;
    const SelfMotionLimit<double> r =
        limitSelfMotion(this->robot_, this->params_, this->ws_, q_prev, q);
    ASSERT_TRUE(q.allFinite());
    for (int i = 0; i < Model::kDof; ++i) {
      EXPECT_GE(q(i), Model::kQMin[std::size_t(i)]) << "trial " << trial;
      EXPECT_LE(q(i), Model::kQMax[std::size_t(i)]) << "trial " << trial;
    }
    if (!r.applied) {
      EXPECT_EQ(q, q_ref);
    }
  }
}

TEST(SelfMotionLimitParams, BadRatesAndPeriodsAreRejected) {
  for (const double rate : {-0.1, std::nan(""), HUGE_VAL}) {
    Params<double> p = paperParams<double>();
    p.self_motion_rate = rate;
    EXPECT_EQ(validateParams(p), Status::kInvalidArgument) << rate;
  }
  for (const double period : {0.0, -0.01, std::nan(""), HUGE_VAL}) {
    Params<double> p = paperParams<double>();
    p.reference_period = period;
    EXPECT_EQ(validateParams(p), Status::kInvalidArgument) << period;
  }
  Params<double> off = paperParams<double>();
  off.self_motion_rate = 0.0;
  EXPECT_EQ(validateParams(off), Status::kOk);
}

}  // namespace
}  // namespace coop
