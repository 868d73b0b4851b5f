#pragma once
// Instruction-count markers: count_instructions.sh counts the instructions
// QEMU executes between a call of coopMeasureBegin and the next call of
// coopMeasureEnd. Never inlined, so each call shows up in the exec log under
// the function's name.

extern "C" {
void coopMeasureBegin();
void coopMeasureEnd();
}

namespace coop::cortexm {

/// Announces the next measured segment ("segment SCENARIO PHASE"), then begins it.
void beginSegment(const char* scenario, const char* phase);
inline void endSegment() { coopMeasureEnd(); }

}  // namespace coop::cortexm
