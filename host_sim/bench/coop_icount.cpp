// coop-icount SCENARIO local|group [float|double] [fast|early [ITERATIONS]]:
// one planner call in a noinline wrapper, for `valgrind --tool=callgrind
// --toggle-collect=coopIcountCall` (tests/bench/icount.cmake,
// run_comparison.sh). Without a fourth argument: the paper preset
// (paperParams(), the paper's law and Euler loop); `fast`: the default (the
// smooth law with the Newton solver, every iteration); `early`: the default
// with the bench's early exit (bench_params.hpp). ITERATIONS sets their
// iteration cap (Params::fast_iterations, 1 to kMaxFastIterations; default
// 30), to measure what one iteration of the fixed work costs
// (CONVERGENCE.md (j)). Prints the status.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_params.hpp"
#include "scenarios.hpp"

namespace {

template <typename Scalar>
struct Call {
  const coop::bench::Scenario<Scalar>* s;
  coop::Params<Scalar> params = coop::paperParams<Scalar>();
  coop::PlannerWorkspace<Scalar> ws;
  coop::LocalResult<Scalar> local;
  coop::GroupResult<Scalar> group;
  bool is_group = false;
};

template <typename Scalar>
__attribute__((noinline)) coop::Status run(Call<Scalar>& c) {
  if (c.is_group) {
    return coop::groupOptim(c.s->robot, c.params, c.ws, c.s->q_now, c.s->w_T_goal, c.s->obstacles,
                            c.group);
  }
  return coop::localOptim(c.s->robot, c.params, c.ws, c.s->q_now, c.s->w_T_goal, c.s->obstacles,
                          c.local);
}

enum class Preset { kPaper, kFast, kEarlyExit };

/// The parameters of each preset, as bench_params.hpp builds them (there
/// in double only): paperParams(), Params{} (fastParams) and Params{} with
/// the bench's early exit (fastEarlyExitParams).
template <typename Scalar>
coop::Params<Scalar> presetParams(Preset preset, int iterations) {
  if (preset == Preset::kPaper) return coop::paperParams<Scalar>();
  coop::Params<Scalar> p;
  if (preset == Preset::kEarlyExit) p.early_exit_qdot = Scalar(coop::bench::kFastEarlyExit);
  if (iterations > 0) p.fast_iterations = iterations;
  return p;
}

}  // namespace

// The one function callgrind counts (C linkage: an unmangled name).
extern "C" __attribute__((noinline)) int coopIcountCall(void* call, int is_float) {
  const coop::Status st = is_float != 0 ? run(*static_cast<Call<float>*>(call))
                                        : run(*static_cast<Call<double>*>(call));
  return static_cast<int>(st);
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(
        stderr,
        "usage: coop-icount SCENARIO local|group [float|double] [fast|early [ITERATIONS]]\n"
        "       scenarios:");
    for (const auto& s : coop::bench::icountScenarios())
      std::fprintf(stderr, " %s", s.name.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const bool group = std::strcmp(argv[2], "group") == 0;
  const bool is_float = argc > 3 && std::strcmp(argv[3], "float") == 0;
  if (argc > 3 && !is_float && std::strcmp(argv[3], "double") != 0) {
    std::fprintf(stderr, "coop-icount: unknown scalar %s (float or double)\n", argv[3]);
    return 2;
  }
  Preset preset = Preset::kPaper;
  if (argc > 4 && std::strcmp(argv[4], "fast") == 0) {
    preset = Preset::kFast;
  } else if (argc > 4 && std::strcmp(argv[4], "early") == 0) {
    preset = Preset::kEarlyExit;
  } else if (argc > 4) {
    std::fprintf(stderr, "coop-icount: unknown preset %s (fast or early)\n", argv[4]);
    return 2;
  }
  int iterations = 0;  // the preset's own cap
  if (argc > 5) {
    char* end = nullptr;
    const long n = std::strtol(argv[5], &end, 10);
    // argv[4] is fast or early here: anything else returned above.
    if (end == argv[5] || *end != '\0' || n < 1 || n > coop::kMaxFastIterations) {
      std::fprintf(stderr,
                   "coop-icount: ITERATIONS must be 1 to %d, after fast or early (got %s)\n",
                   coop::kMaxFastIterations, argv[5]);
      return 2;
    }
    iterations = int(n);
  }
  if (argc > 6) {
    std::fprintf(stderr, "coop-icount: unexpected argument %s\n", argv[6]);
    return 2;
  }
  for (const auto& s : coop::bench::icountScenarios()) {
    if (s.name != argv[1]) continue;
    int st = 0;
    if (is_float) {
      const coop::bench::Scenario<float> sf = coop::bench::castScenario<float>(s);
      static Call<float> c;
      c.s = &sf;
      c.is_group = group;
      c.params = presetParams<float>(preset, iterations);
      st = coopIcountCall(&c, 1);
    } else {
      static Call<double> c;
      c.s = &s;
      c.is_group = group;
      c.params = presetParams<double>(preset, iterations);
      st = coopIcountCall(&c, 0);
    }
    std::printf("%s %s: status %d\n", argv[1], argv[2], st);
    return st == 0 ? 0 : 1;
  }
  std::fprintf(stderr, "unknown scenario %s\n", argv[1]);
  return 2;
}
