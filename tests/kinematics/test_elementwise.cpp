#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "elementwise_probe.hpp"

namespace coop::elementwise_test {
namespace {

template <typename Scalar>
bool sameBits(Scalar a, Scalar b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <typename Array, typename Scalar>
void expectBitsOfReference(const Array& got, const Array& x, const Array& y, Scalar s) {
  for (Eigen::Index i = 0; i < got.size(); ++i) {
    const Scalar want = probeReference(x(i), y(i), s);
    EXPECT_TRUE(sameBits(got(i), want)) << "coefficient " << i << ": " << got(i) << " vs " << want;
  }
}

TEST(Elementwise, WholeArrayFormGivesEachCoefficientsScalarResult) {
  const Array8d x = probeX();
  const Array8d y = probeY();
  for (const double s : {0.0, 0.5, 2.0}) {
    const Array8d got = elementwise::apply<Array8d>(ProbeKernel<WholeArrays>{}, x + 0.0, y, s);
    expectBitsOfReference(got, x, y, s);
  }
}

TEST(Elementwise, CompactFormGivesTheSameBitsAsTheWholeArrayForm) {
  const Array8d x = probeX();
  const Array8d y = probeY();
  for (const double s : {0.0, 0.5, 2.0}) {
    const Array8d whole = elementwise::apply<Array8d>(ProbeKernel<WholeArrays>{}, x, y, s);
    const Array8d compact = applyCompact(x, y, s);
    expectBitsOfReference(compact, x, y, s);
    for (Eigen::Index i = 0; i < x.size(); ++i) EXPECT_TRUE(sameBits(whole(i), compact(i)));
  }
}

TEST(Elementwise, FloatFormsAgreeToWithinEigensVectorSquareRoot) {
  const Array8f x = probeX().cast<float>();
  const Array8f y = probeY().cast<float>();
  const Array8f whole = elementwise::apply<Array8f>(ProbeKernel<WholeArrays>{}, x, y, 0.5f);
  const Array8f compact = applyCompact(x, y, 0.5f);
  expectBitsOfReference(compact, x, y, 0.5f);
  // Eigen's vectorised float square root (EIGEN_FAST_MATH, its default) is a
  // reciprocal-root estimate and a Newton step: within an ulp or two of the
  // correctly rounded root, not the same bits (double's is exact).
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const float want = probeReference(x(i), y(i), 0.5f);
    EXPECT_LE(std::abs(whole(i) - want), 2.5e-7f * std::abs(want)) << "coefficient " << i;
  }
}

TEST(Elementwise, ApplyIntoWritesEachOutputAsTheScalarKernelInBothForms) {
  const Array8d x = probeX() * 1.5 - 0.25;  // below 0, inside [0, 1], above 1
  Array8d whole_a;
  Array8d whole_b;
  // An expression operand, evaluated once for the kernel.
  elementwise::applyInto(ProbePairKernel<WholeArrays>{}, x + 0.0, whole_a, whole_b);
  Array8d compact_a;
  Array8d compact_b;
  applyIntoCompact(x, compact_a, compact_b);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double a;
    double b;
    probePairReference(x(i), a, b);
    EXPECT_TRUE(sameBits(whole_a(i), a)) << "coefficient " << i;
    EXPECT_TRUE(sameBits(whole_b(i), b)) << "coefficient " << i;
    EXPECT_TRUE(sameBits(compact_a(i), a)) << "coefficient " << i;
    EXPECT_TRUE(sameBits(compact_b(i), b)) << "coefficient " << i;
  }
}

TEST(Elementwise, ScalarOperandsAndTypesAreThoseOfTheKernel) {
  static_assert(std::is_same_v<elementwise::Plain<double>, double>);
  static_assert(std::is_same_v<elementwise::Plain<const Array8d&>, Array8d>);
  static_assert(std::is_same_v<elementwise::ScalarOf<Array8f>, float>);
  // A kernel on one scalar is the same kernel: the per-coefficient form.
  const double one = ProbeKernel<WholeArrays>{}(0.25, 0.125, 0.5);
  EXPECT_TRUE(sameBits(one, probeReference(0.25, 0.125, 0.5)));
}

}  // namespace
}  // namespace coop::elementwise_test
