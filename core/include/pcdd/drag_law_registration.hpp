#pragma once
// How a drag law enters the registry of make_drag_law: one line in its own .cpp, at global
// scope,
//     PCDD_REGISTER_DRAG_LAW(Gidaspow)
// for the class pcdd::drag::Gidaspow, whose constructor takes `const DragCoefficients&`.
// core/CMakeLists.txt collects these lines from core/src/drag_*.cpp into the list that
// drag_law.cpp compiles in. That list refers to each law's entry function, so the linker keeps
// every law's object file also when pcdd_core is a static library (a self-registering static
// object in a file nobody refers to would be dropped with it).
#include <memory>
#include <vector>

#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

struct DragLawEntry {
  const char* name;
  const std::vector<DragCoefficient>& (*declared)();
  std::unique_ptr<DragLaw> (*make)(const DragCoefficients& given);
};

}  // namespace pcdd::drag

#define PCDD_REGISTER_DRAG_LAW(Law)                                                      \
  namespace pcdd::drag {                                                                 \
  const DragLawEntry& registered_##Law() {                                               \
    static const DragLawEntry entry{                                                     \
        #Law, &Law::declared_coefficients,                                               \
        [](const DragCoefficients& given) -> std::unique_ptr<DragLaw> {                  \
          return std::make_unique<Law>(given);                                           \
        }};                                                                              \
    return entry;                                                                        \
  }                                                                                      \
  }
