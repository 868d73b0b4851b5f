// The kinematics of every model never touch the heap: an allocation counter sees zero
// allocations and Eigen's runtime no-malloc guard (live: this file is built
// without NDEBUG) stays silent, after one warm-up call.
#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"
#include "support/allocation_counter.hpp"
#include "support/models.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

#ifdef NDEBUG
#error "this test needs Eigen's asserts: build it without NDEBUG"
#endif

template <typename Scalar, typename Model>
Scalar runKinematics(const JointVector<Scalar, Model>& q, KinematicsData<Scalar, Model>& data,
                     const Transform<Scalar>& grasp) {
  forwardKinematics(data, q);
  Jacobian<Scalar, Model> J;
  objectJacobian(data, grasp, J);
  LinearJacobian<Scalar, Model> Jv;
  Scalar sum = J.sum();
  for (const Poi poi : kAllPois) {
    poiLinearJacobian(data, grasp, poi, Jv);
    sum += Jv.sum();
  }
  const Vec6<Scalar> e = poseError(data.tcp, objectPose(data, grasp));
  PoseSet<Scalar, 8> set;
  for (int i = 0; i < 8; ++i) (void)set.push(objectPose(data, grasp), Scalar(1 + i));
  Transform<Scalar> mean;
  if (poseMean(set, mean) != Status::kOk) return Scalar(-1);
  return sum + e.sum() + mean.p.sum() + logSO3(mean.R).sum();
}

template <typename Scalar, typename Model>
void expectNoAllocations() {
  std::mt19937 rng(1);
  KinematicsData<Scalar, Model> data;
  Transform<Scalar> grasp;
  grasp.p = Vec3<Scalar>(Scalar(0.17), Scalar(0), Scalar(0));
  const JointVector<Scalar, Model> warm = test::readyPose<Model>().template cast<Scalar>();
  ASSERT_TRUE(std::isfinite(runKinematics(warm, data, grasp)));
  Eigen::internal::set_is_malloc_allowed(false);
  test::AllocationScope scope;
  Scalar total = 0;
  for (int n = 0; n < 100; ++n) {
    total += runKinematics(
        JointVector<Scalar, Model>(test::randomJoints<Model>(rng).template cast<Scalar>()), data,
        grasp);
  }
  const std::size_t allocations = scope.count();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(allocations, 0u);
  // NaN-initialised matrices would propagate here if any coefficient were left unset.
  EXPECT_TRUE(std::isfinite(total));
}

template <typename Model>
class KinematicsNoHeapOf : public ::testing::Test {};
TYPED_TEST_SUITE(KinematicsNoHeapOf, test::AllModels, test::ModelName);

TYPED_TEST(KinematicsNoHeapOf, DoubleMakesNoAllocation) {
  expectNoAllocations<double, TypeParam>();
}
TYPED_TEST(KinematicsNoHeapOf, FloatMakesNoAllocation) { expectNoAllocations<float, TypeParam>(); }

TEST(KinematicsNoHeap, TheGuardsAreLive) {
  // Negative controls: a dynamic Eigen matrix is seen by the counter and trips the guard.
  test::AllocationScope scope;
  Eigen::MatrixXd m(16, 16);
  m.setZero();
  if (test::countsMalloc()) {
    EXPECT_GE(scope.count(), 1u);
  }
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::MatrixXd big(32, 32);
        big.setOnes();
      },
      "");
}

}  // namespace
}  // namespace coop
