// coop-cycle-probe [--model panda|iiwa14] [--preset default|paper] [--segments]
// SCENARIO|all: runs robot 1's coordinated cycle of one CycleScenario (or of
// each in turn) once per scenario, for the Panda (default) or the iiwa 14,
// with the planner's default preset (as the images) or the paper preset.
//   valgrind --tool=callgrind --toggle-collect=coopHostCycle coop-cycle-probe NAME
// counts the host instructions of exactly one cycle (callgrind_cycle.sh).
// With --segments each phase is bracketed by coopMeasureBegin/End and
// announced on stderr as "segment SCENARIO PHASE", so that
// count_instructions.sh counts the phases under qemu-user (aarch64, armhf).

#include <cstdio>
#include <cstring>

#include "coop/targets/coordinated_cycle.hpp"

extern "C" __attribute__((noinline, used)) void coopMeasureBegin() {
  asm volatile("" ::: "memory");
}
extern "C" __attribute__((noinline, used)) void coopMeasureEnd() { asm volatile("" ::: "memory"); }

namespace {

struct NoProbe {
  void begin() {}
  void end() {}
};

struct SegmentProbe {
  const char* scenario = "";
  int phase = 0;
  void begin() {
    static constexpr const char* kPhases[3] = {"local", "agree", "group"};
    std::fprintf(stderr, "segment %s %s\n", scenario, kPhases[phase++ % 3]);
    std::fflush(stderr);
    coopMeasureBegin();
  }
  void end() { coopMeasureEnd(); }
};

coop::targets::CycleState<double, coop::PandaModel> g_panda;
coop::targets::CycleState<double, coop::Iiwa14Model> g_iiwa14;
bool g_is_iiwa14 = false;
bool g_paper_preset = false;
bool g_segments = false;
const char* g_name = "";

template <typename Model>
int runOneCycle(coop::targets::CycleState<double, Model>& state) {
  if (g_segments) {
    SegmentProbe probe;
    probe.scenario = g_name;
    return coop::targets::runCycle(state, probe).ok() ? 0 : 1;
  }
  NoProbe probe;
  return coop::targets::runCycle(state, probe).ok() ? 0 : 1;
}

}  // namespace

extern "C" __attribute__((noinline)) int coopHostCycle() {
  return g_is_iiwa14 ? runOneCycle(g_iiwa14) : runOneCycle(g_panda);
}

int main(int argc, char** argv) {
  int arg = 1;
  if (arg + 1 < argc && std::strcmp(argv[arg], "--model") == 0) {
    g_is_iiwa14 = std::strcmp(argv[arg + 1], coop::Iiwa14Model::kName) == 0;
    if (!g_is_iiwa14 && std::strcmp(argv[arg + 1], coop::PandaModel::kName) != 0) {
      std::fprintf(stderr, "coop-cycle-probe: unknown model '%s'\n", argv[arg + 1]);
      return 2;
    }
    arg += 2;
  }
  if (arg + 1 < argc && std::strcmp(argv[arg], "--preset") == 0) {
    g_paper_preset = std::strcmp(argv[arg + 1], "paper") == 0;
    if (!g_paper_preset && std::strcmp(argv[arg + 1], "default") != 0) {
      std::fprintf(stderr, "coop-cycle-probe: unknown preset '%s'\n", argv[arg + 1]);
      return 2;
    }
    arg += 2;
  }
  if (arg < argc && std::strcmp(argv[arg], "--segments") == 0) {
    g_segments = true;
    ++arg;
  }
  if (arg + 1 != argc) {
    std::fprintf(stderr,
                 "usage: coop-cycle-probe [--model panda|iiwa14] [--preset default|paper] "
                 "[--segments] SCENARIO|all\n"
                 "scenarios:");
    for (const auto s : coop::targets::kAllCycleScenarios) {
      std::fprintf(stderr, " %s", coop::targets::toString(s));
    }
    std::fprintf(stderr, "\n");
    return 2;
  }
  const bool all = std::strcmp(argv[arg], "all") == 0;
  int ran = 0;
  int failed = 0;
  for (const auto s : coop::targets::kAllCycleScenarios) {
    g_name = coop::targets::toString(s);
    if (!all && std::strcmp(argv[arg], g_name) != 0) continue;
    if (g_is_iiwa14) {
      coop::targets::prepareCycle(s, g_iiwa14);
      if (g_paper_preset) g_iiwa14.params = coop::paperParams<double, coop::Iiwa14Model>();
    } else {
      coop::targets::prepareCycle(s, g_panda);
      if (g_paper_preset) g_panda.params = coop::paperParams<double, coop::PandaModel>();
    }
    const int rc = coopHostCycle();
    const double q_d0 = g_is_iiwa14 ? g_iiwa14.group.q_d(0) : g_panda.group.q_d(0);
    std::printf("%s: %s, q_d[0] = %.9f rad\n", g_name, rc == 0 ? "ok" : "planner error", q_d0);
    ++ran;
    failed += rc;
  }
  if (ran == 0) {
    std::fprintf(stderr, "coop-cycle-probe: unknown scenario '%s'\n", argv[arg]);
    return 2;
  }
  return failed == 0 ? 0 : 1;
}
