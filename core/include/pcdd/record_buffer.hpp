#pragma once
// A std::vector<double> whose resize() leaves new elements uninitialised. The porosity
// estimator's point records are rewritten in full at every call (every few DEM steps), and
// the wall images are written into room made for one image per point and then cut to the
// images made: with std::vector's value-initialisation each such resize zero-filled that room
// first (measured, bench/core/README.md).
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace pcdd {

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  // Value-initialisation (T()) becomes default-initialisation: nothing for a double.
  template <class U>
  void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

using RecordBuffer = std::vector<double, DefaultInitAllocator<double>>;

}  // namespace pcdd
