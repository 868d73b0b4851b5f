// The compact (per-coefficient) form of elementwise::apply and applyInto, as the Cortex-M
// images build it, for test_elementwise.cpp to compare. Only this
// translation unit defines the macro; its kernel type is its own.
#define COOP_PLANNER_COMPACT 1

#include "elementwise_probe.hpp"

namespace coop::elementwise_test {

Array8d applyCompact(const Array8d& x, const Array8d& y, double s) {
  // An expression operand as well as plain ones, as the planner passes.
  return elementwise::apply<Array8d>(ProbeKernel<PerCoefficient>{}, x + 0.0, y, s);
}

Array8f applyCompact(const Array8f& x, const Array8f& y, float s) {
  return elementwise::apply<Array8f>(ProbeKernel<PerCoefficient>{}, x + 0.0f, y, s);
}

void applyIntoCompact(const Array8d& x, Array8d& a, Array8d& b) {
  elementwise::applyInto(ProbePairKernel<PerCoefficient>{}, x, a, b);
}

}  // namespace coop::elementwise_test
