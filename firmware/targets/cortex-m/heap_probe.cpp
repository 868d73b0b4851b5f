// Must not link: proves the linker script's no-heap ASSERT works. Built only
// by the test cortex_m.no_heap_guard_rejects_*, which expects the link error.

#include <cstdlib>

#include "startup.hpp"

int imageMain() {
#ifdef COOP_PROBE_OPERATOR_NEW
  int* volatile p = new int(42);
  const int v = *p;
  delete p;
  return v == 42 ? 0 : 1;
#else
  void* volatile p = std::malloc(16);
  std::free(p);
  return p != nullptr ? 0 : 1;
#endif
}
