// Test image 2: robot 1's coordinated cycle (LocalOptim, agreement with a
// fixed proposal of robot 2, GroupOptim) on the paper's set-up and on the
// constant-time scenarios, in COOP_TARGET_SCALAR for the arm COOP_TARGET_MODEL,
// checked against the host's double results (the Panda's: the committed
// reference values are its only ones; an image for another model checks that
// every phase succeeds with finite joints inside the model's limits, and
// prints how closely GroupOptim holds the agreed object pose). Prints the
// results, the planner objects' sizes and the
// stack high-water mark; brackets every phase with coopMeasureBegin/End for
// count_instructions.sh. Exit status 0 when every scenario is within tolerance.

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "console.hpp"
#include "coop/targets/compare.hpp"
#include "coop/targets/coordinated_cycle.hpp"
#include "coop/targets/cycle_checks.hpp"
#include "coop/targets/reference_values.hpp"
#include "markers.hpp"
#include "planner_instances.hpp"
#include "startup.hpp"

namespace {

using coop::cortexm::console;
using Scalar = COOP_TARGET_SCALAR;
using Model = COOP_TARGET_MODEL;
using State = coop::targets::CycleState<Scalar, Model>;
constexpr bool kIsDouble = sizeof(Scalar) == sizeof(double);
constexpr bool kHasReference = std::is_same_v<Model, coop::PandaModel>;
constexpr std::size_t kValues = coop::targets::cycleValueCount<Model>();
// Issue 6: double targets reproduce the host to 1e-9 rad, float within 1e-3
// rad. A float target is compared with the host's float run of the same
// planner (kCycleValuesFloat); the planner's own float-vs-double difference is
// printed by the host test ReferenceValues (it is not the target's). Only
// the joints of a phase whose reference settled are compared
// (coop::targets::isSettledJointValue); every scenario must keep its joints
// finite and inside the limits.
constexpr double kJointTolerance = kIsDouble ? 1e-9 : 1e-3;

// Only the reference of this image's scalar is linked (1.5 KB of flash each).
const auto& referenceCycle(std::size_t i) {
  if constexpr (kIsDouble) {
    return coop::targets::reference::kCycleValues[i];
  } else {
    return coop::targets::reference::kCycleValuesFloat[i];
  }
}

// The planner's objects live in static storage: their size is static RAM.
State g_state;
double g_values[kValues];

struct MarkerProbe {
  const char* scenario = "";
  int phase = 0;
  void begin() {
    static constexpr const char* kPhases[3] = {"local", "agree", "group"};
    coop::cortexm::beginSegment(scenario, kPhases[phase % 3]);
    ++phase;
  }
  void end() { coop::cortexm::endSegment(); }
};

void printJoints(const char* label, const double* q) {
  console().text("  ").text(label).text(" [rad]:");
  for (int i = 0; i < 7; ++i) console().text(" ").fixed(q[i], 9);
  console().newline();
}

void printPosition(const char* label, const double* p) {
  console().text("  ").text(label).text(" p [m]:");
  for (int i = 0; i < 3; ++i) console().text(" ").fixed(p[i], 9);
  console().newline();
}

void printObject(const char* name, std::size_t bytes) {
  console().text("object ").text(name).text(" ").integer(static_cast<std::int64_t>(bytes));
  console().newline();
}

}  // namespace

int imageMain() {
  console()
      .text("planner image, scalar = ")
      .text(kIsDouble ? "double" : "float")
      .text(", model = ")
      .text(Model::kName)
      .newline();
  printObject("Params", sizeof(g_state.params));
  printObject("RobotSetup", sizeof(g_state.setup));
  printObject("PlannerWorkspace", sizeof(g_state.workspace));
  printObject("ObstacleSet", sizeof(g_state.w_obstacles));
  printObject("PoseSet", sizeof(g_state.proposals));
  printObject("LocalResult", sizeof(g_state.local));
  printObject("GroupResult", sizeof(g_state.group));
  printObject("CycleState_total", sizeof(g_state));

  bool all_ok = true;
  double worst_joint = 0.0;
  double worst_any = 0.0;
  for (std::size_t i = 0; i < coop::targets::kCycleScenarioCount; ++i) {
    const coop::targets::CycleScenario scenario = coop::targets::kAllCycleScenarios[i];
    coop::targets::prepareCycle(scenario, g_state);
    MarkerProbe probe;
    probe.scenario = coop::targets::toString(scenario);
    const coop::targets::CycleStatus st = coop::targets::runCycle(g_state, probe);
    coop::targets::flattenCycle(g_state, g_values);

    double joint_diff = 0.0;      // the settled joints (checked)
    double unsettled_diff = 0.0;  // the others (printed)
    double any_diff = 0.0;
    const bool inside = coop::targets::jointsInsideLimits(g_state);
    if constexpr (kHasReference) {
      const auto& expected = referenceCycle(i);
      static_assert(coop::targets::reference::kCycleValues[0].size() == kValues,
                    "reference header out of date");
      for (std::size_t k = 0; k < kValues; ++k) {
        if (!coop::targets::isJointValue<Model>(k)) continue;
        const double d = coop::targets::maxAbsDifference(&g_values[k], &expected[k], 1);
        double& worst = coop::targets::isSettledJointValue<Scalar, Model>(k, expected.data())
                            ? joint_diff
                            : unsettled_diff;
        if (d > worst) worst = d;
      }
      any_diff = coop::targets::maxAbsDifference(g_values, expected.data(), kValues);
    }
    const bool ok = st.ok() && inside && joint_diff <= kJointTolerance;
    all_ok = all_ok && ok;
    if (joint_diff > worst_joint) worst_joint = joint_diff;
    if (any_diff > worst_any) worst_any = any_diff;

    console()
        .text("scenario ")
        .text(probe.scenario)
        .text(": local ")
        .text(coop::toString(st.local))
        .text(", agree ")
        .text(coop::toString(st.agree))
        .text(", group ")
        .text(coop::toString(st.group))
        .newline();
    printJoints("q_d0", &g_values[0]);
    printPosition("w_T_obj_d0", &g_values[7]);
    printPosition("w_T_obj_d ", &g_values[19]);
    printJoints("q_d ", &g_values[31]);
    if constexpr (kHasReference) {
      console()
          .text("  max |target - host|: settled joints ")
          .scientific(joint_diff, 3)
          .text(" rad, unsettled joints ")
          .scientific(unsettled_diff, 3)
          .text(" rad, all ")
          .scientific(any_diff, 3)
          .text(";");
    }
    console()
        .text("  joints finite and inside the limits: ")
        .text(inside ? "yes" : "NO")
        .text(", |w_T_obj(q_d) - w_T_obj_d|: ")
        .scientific(coop::targets::heldPoseError(g_state), 3)
        .text(" m");
    console().text(ok ? "  ok" : "  FAILED").newline();
  }
  if constexpr (kHasReference) {
    console()
        .text("worst |target - host| joints ")
        .scientific(worst_joint, 3)
        .text(" rad (tolerance ")
        .scientific(kJointTolerance, 1)
        .text("), all values ")
        .scientific(worst_any, 3)
        .newline();
  } else {
    console().text("no host reference for model ").text(Model::kName).newline();
  }
  coop::cortexm::printStackFigures();
  console().text(all_ok ? "PASS" : "FAIL").newline();
  return all_ok ? 0 : 1;
}
