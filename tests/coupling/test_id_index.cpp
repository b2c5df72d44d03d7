// pcdd::coupling::IdIndex against std::unordered_map (the standard library's hash map) on the
// id lists a coupling step sees: consecutive, shuffled, sparse and negative ids, repeats.
#include "pcdd/coupling/id_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <unordered_map>

namespace {

using pcdd::coupling::IdIndex;

void expect_same_as_std(const std::vector<std::int64_t>& ids, const std::vector<std::int64_t>& probes) {
  IdIndex index;
  const auto twice = index.build(ids);
  std::unordered_map<std::int64_t, std::size_t> ref;
  std::optional<std::int64_t> ref_twice;
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (!ref.emplace(ids[i], i).second && !ref_twice) ref_twice = ids[i];
  EXPECT_EQ(twice, ref_twice);
  for (std::int64_t id : probes) {
    const auto it = ref.find(id);
    EXPECT_EQ(index.find(id), it == ref.end() ? IdIndex::npos : it->second) << "id " << id;
  }
}

TEST(IdIndex, ConsecutiveShuffledSparseAndNegativeIdsAsTheStandardMap) {
  std::mt19937_64 rng(7);
  for (std::size_t n : {0u, 1u, 2u, 15u, 16u, 17u, 1000u, 8230u}) {
    std::vector<std::int64_t> ids(n);
    for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i) + 1;
    std::vector<std::int64_t> probes = ids;
    probes.push_back(0);
    probes.push_back(static_cast<std::int64_t>(n) + 1);
    probes.push_back(-1);
    expect_same_as_std(ids, probes);
    std::shuffle(ids.begin(), ids.end(), rng);
    expect_same_as_std(ids, probes);
    // Sparse ids over the whole range, multiples of a power of two (a weak hash collides).
    for (auto& id : ids) id = static_cast<std::int64_t>(rng()) & ~std::int64_t{1023};
    probes = ids;
    for (int k = 0; k < 100; ++k) probes.push_back(static_cast<std::int64_t>(rng()));
    expect_same_as_std(ids, probes);
  }
}

TEST(IdIndex, ReportsTheFirstRepeatedIdAndKeepsItsFirstPosition) {
  IdIndex index;
  const std::vector<std::int64_t> ids = {5, 9, 7, 9, 5};
  const auto twice = index.build(ids);
  ASSERT_TRUE(twice.has_value());
  EXPECT_EQ(*twice, 9);
  EXPECT_EQ(index.find(9), 1u);
  EXPECT_EQ(index.find(5), 0u);
  EXPECT_EQ(index.find(7), 2u);
}

TEST(IdIndex, RebuildForgetsTheLastList) {
  IdIndex index;
  index.build(std::vector<std::int64_t>{1, 2, 3});
  index.build(std::vector<std::int64_t>{4});
  EXPECT_EQ(index.find(1), IdIndex::npos);
  EXPECT_EQ(index.find(4), 0u);
  EXPECT_EQ(index.size(), 1u);
}

}  // namespace
