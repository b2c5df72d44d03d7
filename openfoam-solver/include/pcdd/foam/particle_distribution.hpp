#pragma once
// Moves each particle's data from the rank that holds it on the DEM side (its "origin") to
// every CFD rank whose cells it can overlap, and per-particle sums back (issue 5, in-process
// transport: no rank gathers every particle).
//
//   plan()       decides the copies: particle i of this rank goes to every rank whose cell
//                bounding box, grown by the particle's radius, contains it (x-y only for a
//                quasi-2D slab); a particle near no rank's cells goes to its own rank, so that
//                it still gets an answer. The boxes are allgathered once (7 numbers a rank).
//   forward()    per-origin values -> per-copy values. The copies on a rank are ordered by
//                origin rank, then by the origin's order: with one rank it is the identity.
//   combine()    per-copy partial sums (each rank's share of a particle's sum over cells) ->
//                the particle's total on every copy: the partials go to the origin, which sums
//                them in rank order starting from the first (one copy: the value itself,
//                bitwise), and the total goes back to every copy. So every copy of a particle
//                computes with the same numbers.
//   from_primary() per-copy values -> per-origin values, taken from the particle's primary
//                copy (its lowest destination rank); every particle has exactly one primary
//                copy, which is what global diagnostics count.
//   route_by_id() values reported per particle id on whatever rank holds the particle now (the
//                DEM may migrate or delete particles during a coupling step) -> summed per
//                origin particle of the last plan(), through a directory rank (id mod size).
//
// All calls are collective over the communicator; errors (an id not in the planned set) are
// agreed on collectively and thrown on every rank as pcdd::coupling::ProtocolError.
//
// Called every coupling step, so nothing allocates once the sizes have been seen: results go
// into caller-owned vectors (resized, storage kept), and the send/receive and bookkeeping
// buffers are members (mutable: scratch of const calls, so one object must not be used from
// two threads at once — every call is an MPI collective anyway).
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pcdd/foam/distributed_particles.hpp"

namespace pcdd {
namespace foam {

struct RankBox {
  double lo[3] = {0.0, 0.0, 0.0};
  double hi[3] = {0.0, 0.0, 0.0};
  bool empty = true;  // a rank without cells
};

class ParticleDistribution final : public DistributedParticles {
 public:
  // comm is duplicated (the distribution's messages never mix with anyone else's). dims = 2:
  // compare x and y only (a quasi-2D slab one cell thick), 3: all three.
  ParticleDistribution(MPI_Comm comm, const RankBox& local_cells, int dims);
  ~ParticleDistribution() override;
  ParticleDistribution(const ParticleDistribution&) = delete;
  ParticleDistribution& operator=(const ParticleDistribution&) = delete;

  // position: 3n (x,y,z interleaved), radius: n, id: n — this rank's particles (origin order).
  void plan(const std::vector<double>& position, const std::vector<double>& radius,
            const std::vector<std::int64_t>& id);

  std::size_t origins() const { return n_origin_; }  // this rank's particles in plan()
  std::size_t copies() const { return n_copy_; }     // copies held by this rank

  // The outputs (per_copy, per_origin, out) are resized and overwritten; each may be the same
  // vector as the call's input.
  void forward(const std::vector<double>& per_origin, int width,
               std::vector<double>& per_copy) const;
  void combine(double* per_copy, std::size_t n_copies, int width) const override;
  bool primary(std::size_t copy) const override { return primary_[copy] != 0; }
  void from_primary(const std::vector<double>& per_copy, int width,
                    std::vector<double>& per_origin) const;
  // ids: the particles reported on this rank, values: width numbers each. out: width numbers
  // per origin particle of the last plan(), zero for particles nobody reported.
  void route_by_id(const std::vector<std::int64_t>& ids, const std::vector<double>& values,
                   int width, std::vector<double>& out) const;

  // Whether any rank says true (to agree on an error before throwing on every rank).
  bool any(bool local) const;

  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  // Origin -> copies in two halves, so that the destination may be the source: pack_copies
  // fills send_ (block r holds send_index_[send_offset_[r] ...]), send_copies delivers it into
  // per_copy (n_copy_ × width numbers).
  void pack_copies(const double* per_origin, int width) const;
  void send_copies(int width, double* per_copy) const;
  // Copies -> origin: into slots (send_index_.size() × width), per (destination rank, slot) in
  // send order. per_copy must not overlap slots.
  void to_origins(const double* per_copy, int width, double* slots) const;
  // The plan's counts and offsets times width (copies <-> origins, in the given direction).
  void scale_layout(bool to_copies, int width) const;

  // One directory entry of route_by_id: a planned particle, the rank that planned it and its
  // index there; rank -1 = an empty slot.
  struct Planned {
    std::int64_t id;
    int rank;
    double index;
  };
  // The directory slot where the search for id starts.
  std::size_t directory_slot(std::int64_t id) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1, dims_ = 3;
  std::vector<RankBox> boxes_;
  std::size_t n_origin_ = 0, n_copy_ = 0;
  std::vector<std::int64_t> origin_id_;
  std::vector<int> send_count_, send_offset_;  // particles to each rank
  std::vector<int> recv_count_, recv_offset_;  // copies from each rank
  std::vector<std::size_t> send_index_;        // origin index of each sent slot
  std::vector<int> first_dest_;                // per origin: its primary copy's rank
  std::vector<char> primary_;                  // per copy

  // Scratch kept between calls (see the top). plan():
  std::vector<std::vector<std::size_t>> plan_to_;  // per destination rank: origin indices
  std::vector<double> plan_flags_, plan_got_;
  // forward/combine/from_primary:
  mutable std::vector<double> send_;                   // packed for the copies
  mutable std::vector<double> slots_, total_;          // per sent slot / per origin
  mutable std::vector<char> seen_;                     // per origin
  mutable std::vector<int> wsc_, wso_, wrc_, wro_;     // scaled layout
  // route_by_id:
  mutable std::vector<std::vector<double>> per_rank_;  // outgoing, one block per rank
  mutable std::vector<double> flat_, arrived_;
  mutable std::vector<int> rsc_, rso_, rrc_, rro_;
  mutable std::vector<Planned> directory_;             // hash table, 2^directory_bits_ slots
  mutable int directory_bits_ = 4;
};

}  // namespace foam
}  // namespace pcdd
