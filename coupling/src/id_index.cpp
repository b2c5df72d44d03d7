#include "pcdd/coupling/id_index.hpp"

namespace pcdd::coupling {

std::optional<std::int64_t> IdIndex::build(const std::int64_t* ids, std::size_t n) {
  // A power of two at least twice the entries (at most half full: short probe runs).
  int bits = 4;
  while ((std::size_t{1} << bits) < 2 * n) ++bits;
  const std::size_t capacity = std::size_t{1} << bits;
  slots_.assign(capacity, Slot{0, npos});
  mask_ = capacity - 1;
  shift_ = 64 - bits;
  size_ = n;
  std::optional<std::int64_t> twice;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t h = slot_of(ids[i]);
    while (slots_[h].position != npos && slots_[h].id != ids[i]) h = (h + 1) & mask_;
    if (slots_[h].position != npos) {
      if (!twice) twice = ids[i];
      continue;
    }
    slots_[h] = Slot{ids[i], i};
  }
  return twice;
}

}  // namespace pcdd::coupling
