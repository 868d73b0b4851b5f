// coop-cycle-probe SCENARIO: runs robot 1's coordinated cycle of one
// CycleScenario once, inside coopHostCycle, so that
//   valgrind --tool=callgrind --toggle-collect=coopHostCycle coop-cycle-probe NAME
// counts the host instructions of exactly one cycle (callgrind_cycle.sh).

#include <cstdio>
#include <cstring>

#include "coop/targets/coordinated_cycle.hpp"

namespace {

struct NoProbe {
  void begin() {}
  void end() {}
};

coop::targets::CycleState<double> g_state;

}  // namespace

extern "C" __attribute__((noinline)) int coopHostCycle() {
  NoProbe probe;
  return coop::targets::runCycle(g_state, probe).ok() ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: coop-cycle-probe SCENARIO\nscenarios:");
    for (const auto s : coop::targets::kAllCycleScenarios) {
      std::fprintf(stderr, " %s", coop::targets::toString(s));
    }
    std::fprintf(stderr, "\n");
    return 2;
  }
  for (const auto s : coop::targets::kAllCycleScenarios) {
    if (std::strcmp(argv[1], coop::targets::toString(s)) != 0) continue;
    coop::targets::prepareCycle(s, g_state);
    const int rc = coopHostCycle();
    std::printf("%s: %s, q_d[0] = %.9f rad\n", argv[1], rc == 0 ? "ok" : "planner error",
                static_cast<double>(g_state.group.q_d(0)));
    return rc;
  }
  std::fprintf(stderr, "coop-cycle-probe: unknown scenario '%s'\n", argv[1]);
  return 2;
}
