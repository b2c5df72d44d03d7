// The concurrent scheme's look-ahead (openfoam-solver/src/gasAtLastParticles.H): the values
// stored per particle after a step come back for the same particles by id, in the next set's
// order, when that set holds no new particle; otherwise nothing is used. The reference is the
// stored values themselves, looked up by id.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "gasAtLastParticles.H"

namespace {

using Foam::label;
using Foam::List;
using Foam::scalar;
using Foam::vector;

pcdd::foam::ParticleSet set_of(const std::vector<std::int64_t>& ids, std::size_t membership) {
  pcdd::foam::ParticleSet s;
  s.id = ids;
  s.membership = membership;
  s.position.resize(ids.size());
  s.velocity.resize(ids.size());
  s.diameter.assign(ids.size(), 54e-6);
  return s;
}

// Values that say which id they belong to: u = (id, 2 id, 3 id), ∇p = −u, ν = id/10, ε = 1/id.
void store_for(Foam::pcddFoam::gasAtLastParticles& g, const pcdd::foam::ParticleSet& s,
               bool with_eps, bool take = false) {
  const label n = label(s.size());
  List<vector> u(n), gp(n);
  List<scalar> nu(n), eps(with_eps ? n : 0);
  List<bool> overlaps(n);
  for (label i = 0; i < n; ++i) {
    const scalar id = scalar(s.id[i]);
    u[i] = vector(id, 2 * id, 3 * id);
    gp[i] = -u[i];
    nu[i] = id / 10;
    if (with_eps) eps[i] = 1 / id;
    overlaps[i] = s.id[i] % 2 == 0;
  }
  if (take) {
    g.take(s, u, gp, nu, eps, overlaps);
  } else {
    g.store(s, u, gp, nu, eps, overlaps);
  }
}

void expect_values_of(const Foam::pcddFoam::gasAtLastParticles& g,
                      const pcdd::foam::ParticleSet& s, bool with_eps) {
  ASSERT_EQ(g.U().size(), label(s.size()));
  for (label j = 0; j < label(s.size()); ++j) {
    const scalar id = scalar(s.id[j]);
    EXPECT_EQ(g.U()[j], vector(id, 2 * id, 3 * id)) << "id " << s.id[j];
    EXPECT_EQ(g.gradP()[j], vector(-id, -2 * id, -3 * id)) << "id " << s.id[j];
    EXPECT_EQ(g.nu()[j], id / 10) << "id " << s.id[j];
    if (with_eps) EXPECT_EQ(g.epsCell()[j], 1 / id) << "id " << s.id[j];
    EXPECT_EQ(g.overlapsMesh(j), s.id[j] % 2 == 0) << "id " << s.id[j];
  }
}

TEST(GasAtLastParticles, SameParticlesSameOrder) {
  Foam::pcddFoam::gasAtLastParticles g;
  const auto a = set_of({7, 3, 12, 5}, 1);
  store_for(g, a, true);
  EXPECT_TRUE(g.matches(set_of({7, 3, 12, 5}, 1)));
  expect_values_of(g, a, true);
}

TEST(GasAtLastParticles, TakenListsAreStoredAsCopiedOnes) {
  // take() swaps the lists' storage in (pcddFoam's reportParticles.H), twice in a row: the
  // second time the caller's lists hold the first step's storage.
  Foam::pcddFoam::gasAtLastParticles g;
  store_for(g, set_of({7, 3, 12, 5}, 1), true, true);
  const auto b = set_of({9, 3, 12}, 2);
  store_for(g, b, true, true);
  EXPECT_TRUE(g.matches(set_of({9, 3, 12}, 2)));
  expect_values_of(g, b, true);
  const auto c = set_of({12, 9}, 3);  // matched by id from the taken lists
  ASSERT_TRUE(g.matches(c));
  expect_values_of(g, c, true);
}

TEST(GasAtLastParticles, ReorderedAndRemovedAreMatchedById) {
  Foam::pcddFoam::gasAtLastParticles g;
  store_for(g, set_of({7, 3, 12, 5, 40}, 1), true);
  const auto b = set_of({40, 5, 7, 12}, 2);  // 3 removed, the rest in another order
  ASSERT_TRUE(g.matches(b));
  expect_values_of(g, b, true);
  const auto c = set_of({12, 7}, 3);  // and once more from the permuted state
  ASSERT_TRUE(g.matches(c));
  expect_values_of(g, c, true);
}

TEST(GasAtLastParticles, NoCellPorosityStoredStaysEmpty) {
  Foam::pcddFoam::gasAtLastParticles g;
  store_for(g, set_of({1, 2, 3}, 1), false);
  const auto b = set_of({3, 1}, 2);
  ASSERT_TRUE(g.matches(b));
  expect_values_of(g, b, false);
  EXPECT_TRUE(g.epsCell().empty());
}

TEST(GasAtLastParticles, ANewParticleOrNoIdsOrNothingStoredIsNoMatch) {
  Foam::pcddFoam::gasAtLastParticles g;
  EXPECT_FALSE(g.matches(set_of({1, 2}, 1)));  // nothing stored yet
  store_for(g, set_of({1, 2, 3}, 1), true);
  EXPECT_FALSE(g.matches(set_of({1, 2, 4}, 2)));  // 4 is new
  EXPECT_FALSE(g.matches(set_of({}, 3)));         // a source without ids
  // A failed match leaves the stored step as it was.
  const auto back = set_of({3, 2, 1}, 4);
  ASSERT_TRUE(g.matches(back));
  expect_values_of(g, back, true);
  g.clear();  // a write time
  EXPECT_FALSE(g.matches(set_of({3, 2, 1}, 4)));
}

}  // namespace
