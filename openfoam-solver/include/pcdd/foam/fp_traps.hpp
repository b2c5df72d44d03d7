#pragma once
// Floating-point exception traps for one scope. OpenFOAM traps invalid operations, division by
// zero and overflow (FOAM_SIGFPE, on by default) with SIGFPE; stock LIGGGHTS raises such
// exceptions harmlessly (already while setting up a run). The in-process run therefore keeps
// the traps off while LIGGGHTS' code runs and turns the solver's traps back on for each gas
// step it is asked to do. Trapping never changes results, only whether an exception stops.
#include <cfenv>

namespace pcdd {
namespace foam {

class FpTraps {
 public:
  // Sets the trapped exceptions to `mask` (0 = none) until the end of the scope.
  explicit FpTraps(int mask) : saved_(fegetexcept()) { set(mask); }
  ~FpTraps() { set(saved_); }
  FpTraps(const FpTraps&) = delete;
  FpTraps& operator=(const FpTraps&) = delete;

  static int current() { return fegetexcept(); }

 private:
  static void set(int mask) {
    // Flags raised while untrapped must not fire once trapped.
    feclearexcept(FE_ALL_EXCEPT);
    fedisableexcept(FE_ALL_EXCEPT);
    if (mask) feenableexcept(mask);
  }
  int saved_;
};

}  // namespace foam
}  // namespace pcdd
