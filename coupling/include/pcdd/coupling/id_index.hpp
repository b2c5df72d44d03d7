#pragma once
// Particle id -> position in a list, rebuilt every coupling step from the ids a peer sent.
// An open-addressing hash table in kept vectors: rebuilding it allocates nothing once its
// capacity suffices (std::unordered_map allocates a node per particle and step), and a lookup is
// one multiply and, usually, one probe.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace pcdd::coupling {

class IdIndex {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // Indexes ids[0..n): afterwards find(ids[i]) == i. If an id occurs more than once, returns
  // it (the index then holds its first position).
  std::optional<std::int64_t> build(const std::int64_t* ids, std::size_t n);
  std::optional<std::int64_t> build(const std::vector<std::int64_t>& ids) {
    return build(ids.data(), ids.size());
  }

  // The position of id in the list of the last build(), or npos.
  std::size_t find(std::int64_t id) const {
    if (slots_.empty()) return npos;
    for (std::size_t h = slot_of(id);; h = (h + 1) & mask_) {
      const Slot& s = slots_[h];
      if (s.position == npos) return npos;
      if (s.id == id) return s.position;
    }
  }

  std::size_t size() const { return size_; }

 private:
  struct Slot {
    std::int64_t id;
    std::size_t position;  // npos = empty
  };
  std::size_t slot_of(std::int64_t id) const {
    // Fibonacci hashing: consecutive ids (the usual case) spread over the table.
    return static_cast<std::size_t>((static_cast<std::uint64_t>(id) * 0x9E3779B97F4A7C15ull) >>
                                    shift_);
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0;
};

}  // namespace pcdd::coupling
