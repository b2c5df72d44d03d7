// The CFD side of the in-process transport without OpenFOAM or LIGGGHTS: the particle
// distribution over the ranks and the in-process particle source, driven by a scripted DEM
// (the calls fix coupling/pcdd makes) and a scripted gas whose "cells" are the unit square cut
// into one vertical strip per rank. Run with 1 and with 2 (or more) MPI processes.
//
// Independent expectations: which ranks a particle overlaps follows from its position, radius
// and the strips (geometry); a per-particle sum over ranks of a known per-rank share has a
// closed form; with one rank every operation is the identity (bitwise).
#include <mpi.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/foam/in_process_particle_source.hpp"
#include "pcdd/foam/particle_distribution.hpp"

namespace {

using pcdd::foam::InProcessParticleSource;
using pcdd::foam::ParticleDistribution;
using pcdd::foam::RankBox;

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int nranks() {
  int p = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &p);
  return p;
}

// Rank r's cells: x in [r/P, (r+1)/P], y in [0, 1], z in [-0.1, 0.1] (a slab).
RankBox strip(int r) {
  RankBox b;
  b.lo[0] = double(r) / nranks();
  b.hi[0] = double(r + 1) / nranks();
  b.lo[1] = 0.0;
  b.hi[1] = 1.0;
  b.lo[2] = -0.1;
  b.hi[2] = 0.1;
  b.empty = false;
  return b;
}

// The DEM's particles: each rank holds its own, spread over the whole square (the DEM's
// decomposition is not the CFD's), a few of them on strip boundaries, one outside everything.
struct DemParticles {
  std::vector<std::int64_t> id;
  std::vector<double> x, r;  // 3n, n
};
DemParticles dem_particles(int seed_rank) {
  DemParticles p;
  const int n = 23;
  for (int i = 0; i < n; ++i) {
    const std::int64_t id = 1000 * (seed_rank + 1) + i;
    // Deterministic positions, some right at x = 1/2 (the strip boundary with 2 ranks).
    double x = std::fmod(0.137 * (i + 1) * (seed_rank + 2), 1.0);
    if (i % 7 == 3) x = 0.5 + 0.01 * (i % 3 - 1);
    const double y = std::fmod(0.291 * (i + 3), 1.0);
    p.id.push_back(id);
    p.x.insert(p.x.end(), {x, y, 0.0});
    p.r.push_back(0.02 + 0.001 * i);
  }
  // Far away from every cell: must still get an answer (from its own rank).
  p.id.push_back(1000 * (seed_rank + 1) + 99);
  p.x.insert(p.x.end(), {5.0, 5.0, 0.0});
  p.r.push_back(0.01);
  return p;
}

bool overlaps(const RankBox& b, const double* x, double r) {
  for (int k = 0; k < 2; ++k)
    if (!(x[k] + r >= b.lo[k] && x[k] - r <= b.hi[k])) return false;
  return true;
}

// Reference of the sum over ranks q overlapping particle i of the share (q + 1) * s_i.
double expected_share_sum(const double* x, double r, double s) {
  double sum = 0.0;
  int hits = 0;
  for (int q = 0; q < nranks(); ++q)
    if (overlaps(strip(q), x, r)) {
      sum += (q + 1) * s;
      ++hits;
    }
  return hits ? sum : (rank() + 1) * s;  // near nothing: its own rank only
}

TEST(ParticleDistribution, CopiesGoWhereTheParticleOverlapsAndSumsCombine) {
  ParticleDistribution dist(MPI_COMM_WORLD, strip(rank()), 2);
  const DemParticles p = dem_particles(rank());
  const std::size_t n = p.r.size();
  dist.plan(p.x, p.r, p.id);
  ASSERT_EQ(dist.origins(), n);

  // Forward position+id; each copy must overlap this rank's strip (or be a stray of this rank).
  std::vector<double> packed;
  for (std::size_t i = 0; i < n; ++i)
    packed.insert(packed.end(), {p.x[3 * i], p.x[3 * i + 1], p.r[i], double(p.id[i]), 1.0 + i});
  std::vector<double> copies;
  dist.forward(packed, 5, copies);
  ASSERT_EQ(copies.size(), 5 * dist.copies());
  long primaries = 0;
  for (std::size_t c = 0; c < dist.copies(); ++c) {
    const double xy[2] = {copies[5 * c], copies[5 * c + 1]};
    const bool here = overlaps(strip(rank()), xy, copies[5 * c + 2]);
    bool anywhere = false;
    for (int q = 0; q < nranks(); ++q) anywhere = anywhere || overlaps(strip(q), xy, copies[5 * c + 2]);
    EXPECT_TRUE(here || !anywhere) << "copy of id " << copies[5 * c + 3] << " on rank " << rank();
    if (dist.primary(c)) ++primaries;
  }
  // Every particle: exactly one primary copy in total.
  long all_primaries = 0, all_particles = 0, mine = long(n);
  MPI_Allreduce(&primaries, &all_primaries, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&mine, &all_particles, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(all_primaries, all_particles);
  // With several ranks some particles straddle a strip boundary: more copies than particles.
  long copies_here = long(dist.copies()), all_copies = 0;
  MPI_Allreduce(&copies_here, &all_copies, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (nranks() > 1) EXPECT_GT(all_copies, all_particles);
  else EXPECT_EQ(all_copies, all_particles);

  // Each copy holds the share (rank + 1) * s of a two-component sum; combined, every copy has
  // the total over the ranks the particle overlaps.
  std::vector<double> partial(2 * dist.copies());
  for (std::size_t c = 0; c < dist.copies(); ++c) {
    partial[2 * c] = (rank() + 1) * copies[5 * c + 4];
    partial[2 * c + 1] = -(rank() + 1) * 0.5 * copies[5 * c + 4];
  }
  dist.combine(partial.data(), dist.copies(), 2);
  for (std::size_t c = 0; c < dist.copies(); ++c) {
    const double xy[3] = {copies[5 * c], copies[5 * c + 1], 0.0};
    const double s = copies[5 * c + 4];
    // A stray particle's copy sits on its origin rank, which is this one.
    EXPECT_DOUBLE_EQ(partial[2 * c], expected_share_sum(xy, copies[5 * c + 2], s));
    EXPECT_DOUBLE_EQ(partial[2 * c + 1], -0.5 * expected_share_sum(xy, copies[5 * c + 2], s));
  }

  // Back to the origin from the primary copy, in the DEM's order.
  std::vector<double> tag(dist.copies());
  for (std::size_t c = 0; c < dist.copies(); ++c) tag[c] = copies[5 * c + 3];
  std::vector<double> back;
  dist.from_primary(tag, 1, back);
  ASSERT_EQ(back.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(back[i], double(p.id[i]));
}

TEST(ParticleDistribution, OneRankIsTheIdentityBitForBit) {
  if (nranks() != 1) GTEST_SKIP() << "serial property";
  ParticleDistribution dist(MPI_COMM_WORLD, strip(0), 2);
  const DemParticles p = dem_particles(0);
  dist.plan(p.x, p.r, p.id);
  ASSERT_EQ(dist.copies(), p.r.size());
  std::vector<double> v;
  for (std::size_t i = 0; i < p.r.size(); ++i) v.push_back(std::sqrt(2.0 + i) * -1e-3);
  v[1] = -0.0;  // a negative zero stays one (a sum starting from 0 would make it +0)
  std::vector<double> f;
  dist.forward(v, 1, f);
  EXPECT_EQ(f, v);
  std::vector<double> c = v;
  dist.combine(c.data(), c.size(), 1);
  EXPECT_EQ(c, v);
  EXPECT_TRUE(std::signbit(c[1]));
  std::vector<double> back;
  dist.from_primary(v, 1, back);
  EXPECT_EQ(back, v);
  for (std::size_t i = 0; i < p.r.size(); ++i) EXPECT_TRUE(dist.primary(i));
}

TEST(ParticleDistribution, ThreeDimensionsCompareZToo) {
  // A particle above the slab's z range (|z| > 0.1 + r): in 2D (x-y only) it goes to the strip
  // under it, in 3D to no strip, so to its own rank only.
  const std::vector<double> x = {0.99, 0.5, 0.5};
  const std::vector<double> r = {0.05};
  const std::vector<std::int64_t> id = {7 + 100 * rank()};
  ParticleDistribution flat(MPI_COMM_WORLD, strip(rank()), 2), deep(MPI_COMM_WORLD, strip(rank()), 3);
  flat.plan(x, r, id);
  deep.plan(x, r, id);
  const int last = nranks() - 1;  // the strip holding x = 0.99
  long flat_here = long(flat.copies()), deep_here = long(deep.copies());
  EXPECT_EQ(flat_here, rank() == last ? nranks() : 0);
  EXPECT_EQ(deep_here, 1);
}

TEST(ParticleDistribution, ImpulsesFindTheirParticleAfterMigration) {
  ParticleDistribution dist(MPI_COMM_WORLD, strip(rank()), 2);
  const DemParticles p = dem_particles(rank());
  dist.plan(p.x, p.r, p.id);
  // Every particle is now reported by the next rank (it migrated), twice for even ids (two
  // contributions are summed); ids of the particles that rank planned.
  const int from = (rank() + nranks() - 1) % nranks();
  const DemParticles q = dem_particles(from);
  std::vector<std::int64_t> ids;
  std::vector<double> values;
  for (std::size_t i = 0; i < q.id.size(); ++i) {
    const int times = q.id[i] % 2 == 0 ? 2 : 1;
    for (int t = 0; t < times; ++t) {
      ids.push_back(q.id[i]);
      values.insert(values.end(), {double(q.id[i]), 1.0, -2.0});
    }
  }
  std::vector<double> got;
  dist.route_by_id(ids, values, 3, got);
  ASSERT_EQ(got.size(), 3 * p.id.size());
  for (std::size_t i = 0; i < p.id.size(); ++i) {
    const double times = p.id[i] % 2 == 0 ? 2.0 : 1.0;
    EXPECT_EQ(got[3 * i], times * double(p.id[i]));
    EXPECT_EQ(got[3 * i + 1], times);
    EXPECT_EQ(got[3 * i + 2], -2.0 * times);
  }
  // An id nobody planned: an error on EVERY rank (only rank 0 reports it).
  std::vector<std::int64_t> bad_ids;
  std::vector<double> bad_values;
  if (rank() == 0) {
    bad_ids.push_back(77);
    bad_values = {1.0, 2.0, 3.0};
  }
  try {
    std::vector<double> bad_got;
    dist.route_by_id(bad_ids, bad_values, 3, bad_got);
    ADD_FAILURE() << "no error for an unknown id on rank " << rank();
  } catch (const pcdd::coupling::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("particle id 77"), std::string::npos) << e.what();
  }
}

// A scripted gas: β_i = Σ over ranks of the particle's overlap share, computed through the
// solver-side combine, u = (x, y, 0), ∇p = (0, -d, 0); impulses come back as given.
struct ScriptedGas {
  InProcessParticleSource* src = nullptr;
  int steps_left = 2;
  int gas_steps = 0, finished = 0, firsts = 0;
  std::size_t copies = 0;
  std::vector<pcdd::foam::Vec3> impulses;
};

pcdd::coupling::CouplingSettings dem_settings(const std::string& drag) {
  pcdd::coupling::CouplingSettings s;
  s.role = "dem";
  s.dem_time_step = 1e-4;
  s.drag_law = drag;
  s.porosity_source = "kernel";
  return s;
}

void install(InProcessParticleSource& src, ScriptedGas& gas) {
  gas.src = &src;
  src.set_steps({[&gas]() { return gas.steps_left-- > 0; },
                 []() { return std::string("endTime 2e-3 s, deltaT 1e-3 s"); },
                 [&gas]() { ++gas.firsts; },
                 [&gas]() {
                   ++gas.gas_steps;
                   const pcdd::foam::ParticleSet& set = gas.src->particles(0.0, 1e-3);
                   const std::size_t m = set.size();
                   std::vector<double> share(m);
                   for (std::size_t c = 0; c < m; ++c) share[c] = rank() + 1.0;
                   gas.src->distribution().combine(share.data(), m, 1);
                   pcdd::foam::GasAtParticles g;
                   for (std::size_t c = 0; c < m; ++c) {
                     g.beta.push_back(share[c]);
                     g.gas_velocity.push_back({set.position[c][0], set.position[c][1], 0.0});
                     g.grad_p.push_back({0.0, -set.diameter[c], 0.0});
                   }
                   gas.src->receive(g);
                 },
                 [&gas]() {
                   ++gas.finished;
                   gas.copies = gas.src->particles(0.0, 1e-3).size();
                   gas.impulses = *gas.src->impulse_received();
                 }});
}

pcdd::coupling::ParticleState state_of(const DemParticles& p) {
  pcdd::coupling::ParticleState s;
  s.id = p.id;
  s.position = p.x;
  for (std::size_t i = 0; i < p.id.size(); ++i) {
    s.velocity.insert(s.velocity.end(), {0.0, 0.1, 0.0});
    s.diameter.push_back(2.0 * p.r[i]);
    s.porosity.push_back(0.9);
  }
  return s;
}

TEST(InProcessParticleSource, CoupledStepsReturnGasInTheDemsOrder) {
  InProcessParticleSource src({1e-3, "PCDD", "kernel"}, MPI_COMM_WORLD, strip(rank()), 2);
  ScriptedGas gas;
  install(src, gas);
  const pcdd::coupling::CouplingSettings agreed = src.handshake(dem_settings(""));
  EXPECT_EQ(agreed.drag_law, "PCDD");
  EXPECT_EQ(src.dem_steps_per_coupling(), 10);

  const DemParticles p = dem_particles(rank());
  const pcdd::coupling::ParticleState s = state_of(p);
  pcdd::coupling::FluidAtParticles f;  // kept over the steps, as the fix keeps its reply
  for (int step = 0; step < 2; ++step) {
    src.advance(s, f);
    ASSERT_EQ(f.size(), s.size());
    EXPECT_EQ(f.id, s.id);
    for (std::size_t i = 0; i < s.size(); ++i) {
      // β = Σ (q + 1) over the ranks the particle overlaps (the combine), same on all copies.
      EXPECT_DOUBLE_EQ(f.beta[i], expected_share_sum(&p.x[3 * i], p.r[i], 1.0)) << "id " << s.id[i];
      EXPECT_EQ(f.gas_velocity[3 * i], p.x[3 * i]);
      EXPECT_EQ(f.gas_velocity[3 * i + 1], p.x[3 * i + 1]);
      EXPECT_EQ(f.pressure_gradient[3 * i + 1], -2.0 * p.r[i]);
    }
    // Impulses reported in reverse order (ids in any order): every copy gets its particle's.
    pcdd::coupling::ExchangedMomentum m;
    for (std::size_t j = s.size(); j-- > 0;) {
      m.id.push_back(s.id[j]);
      m.impulse.insert(m.impulse.end(), {double(s.id[j]), 0.0, 1e-9});
    }
    src.exchanged(m);
    ASSERT_EQ(gas.impulses.size(), gas.copies);
    for (std::size_t c = 0; c < gas.copies; ++c) EXPECT_EQ(gas.impulses[c][2], 1e-9);
  }
  EXPECT_EQ(gas.firsts, 1);
  EXPECT_EQ(gas.gas_steps, 2);
  EXPECT_EQ(gas.finished, 2);
  EXPECT_EQ(src.coupling_steps(), 2);
  // A third step: past the gas run's end, an error naming the step and endTime on all ranks.
  try {
    src.advance(s, f);
    ADD_FAILURE() << "no error for a step past endTime";
  } catch (const pcdd::coupling::CouplingError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coupling step 3"), std::string::npos) << what;
    EXPECT_NE(what.find("endTime 2e-3 s"), std::string::npos) << what;
  }
}

TEST(InProcessParticleSource, HandshakeMismatchNamesTheField) {
  InProcessParticleSource src({1e-3, "PCDD", "kernel"}, MPI_COMM_WORLD, strip(rank()), 2);
  try {
    src.handshake(dem_settings("WenYu"));
    ADD_FAILURE() << "no mismatch";
  } catch (const pcdd::coupling::HandshakeMismatch& e) {
    EXPECT_EQ(e.field(), "drag_law");
  }
  pcdd::coupling::FluidAtParticles f;
  EXPECT_THROW(src.advance(state_of(dem_particles(rank())), f), pcdd::coupling::ProtocolError);
}

TEST(InProcessParticleSource, NonIntegerStepRatioIsRefused) {
  InProcessParticleSource src({1e-3, "PCDD", "kernel"}, MPI_COMM_WORLD, strip(rank()), 2);
  pcdd::coupling::CouplingSettings s = dem_settings("PCDD");
  s.dem_time_step = 3e-4;
  EXPECT_THROW(src.handshake(s), pcdd::coupling::CouplingError);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Every rank prints its own results; a failure on any rank fails the program.
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0, any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (any && rank() != 0) std::fprintf(stderr, "rank %d: %d failure(s)\n", rank(), failed);
  MPI_Finalize();
  return any;
}
