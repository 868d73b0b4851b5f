#include "markers.hpp"

#include "console.hpp"

extern "C" __attribute__((noinline, used)) void coopMeasureBegin() {
  asm volatile("" ::: "memory");
}
extern "C" __attribute__((noinline, used)) void coopMeasureEnd() { asm volatile("" ::: "memory"); }

namespace coop::cortexm {

void beginSegment(const char* scenario, const char* phase) {
  console().text("segment ").text(scenario).text(" ").text(phase).newline();
  coopMeasureBegin();
}

}  // namespace coop::cortexm
