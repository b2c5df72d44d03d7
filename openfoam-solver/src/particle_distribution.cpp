#include "pcdd/foam/particle_distribution.hpp"

#include <algorithm>
#include <climits>
#include <string>
#include <cstddef>

#include "pcdd/coupling/coupling_error.hpp"

namespace pcdd {
namespace foam {

namespace {

// Sends block r of `send` (send_count[r] numbers from send_offset[r]) to rank r; the receiving
// layout (rc, ro) must be the one that matches. n_send / n_recv: the buffers' lengths.
void exchange(MPI_Comm comm, const double* send, std::size_t n_send,
              const std::vector<int>& send_count, const std::vector<int>& send_offset,
              double* recv, std::size_t n_recv, const std::vector<int>& recv_count,
              const std::vector<int>& recv_offset) {
  // MPI wants non-null buffers on some implementations even for zero counts.
  double send_dummy = 0.0, recv_dummy = 0.0;
  MPI_Alltoallv(n_send ? send : &send_dummy, send_count.data(), send_offset.data(), MPI_DOUBLE,
                n_recv ? recv : &recv_dummy, recv_count.data(), recv_offset.data(), MPI_DOUBLE,
                comm);
}

// The same when the counts that arrive are not known: they are exchanged first; `recv` gets
// what arrived, blocks in rank order, with their counts/offsets.
void all_to_all(MPI_Comm comm, const std::vector<double>& send,
                const std::vector<int>& send_count, const std::vector<int>& send_offset,
                std::vector<int>& recv_count, std::vector<int>& recv_offset,
                std::vector<double>& recv) {
  const std::size_t p = send_count.size();
  recv_count.assign(p, 0);
  recv_offset.assign(p, 0);
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);
  int total = 0;
  for (std::size_t r = 0; r < p; ++r) {
    recv_offset[r] = total;
    total += recv_count[r];
  }
  recv.resize(static_cast<std::size_t>(total));
  exchange(comm, send.data(), send.size(), send_count, send_offset, recv.data(), recv.size(),
           recv_count, recv_offset);
}

// Flattens one vector per destination rank into `out`.
void flatten(const std::vector<std::vector<double>>& per_rank, std::vector<int>& count,
             std::vector<int>& offset, std::vector<double>& out) {
  count.assign(per_rank.size(), 0);
  offset.assign(per_rank.size(), 0);
  out.clear();
  for (std::size_t r = 0; r < per_rank.size(); ++r) {
    offset[r] = static_cast<int>(out.size());
    count[r] = static_cast<int>(per_rank[r].size());
    out.insert(out.end(), per_rank[r].begin(), per_rank[r].end());
  }
}

int directory_rank(std::int64_t id, int size) {
  return static_cast<int>(((id % size) + size) % size);
}

}  // namespace

ParticleDistribution::ParticleDistribution(MPI_Comm comm, const RankBox& local_cells, int dims)
    : dims_(dims) {
  MPI_Comm_dup(comm, &comm_);
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  double mine[7];
  for (int k = 0; k < 3; ++k) {
    mine[k] = local_cells.lo[k];
    mine[3 + k] = local_cells.hi[k];
  }
  mine[6] = local_cells.empty ? 1.0 : 0.0;
  std::vector<double> all(7 * static_cast<std::size_t>(size_));
  MPI_Allgather(mine, 7, MPI_DOUBLE, all.data(), 7, MPI_DOUBLE, comm_);
  boxes_.resize(static_cast<std::size_t>(size_));
  for (int r = 0; r < size_; ++r) {
    RankBox& b = boxes_[static_cast<std::size_t>(r)];
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = all[7 * r + k];
      b.hi[k] = all[7 * r + 3 + k];
    }
    b.empty = all[7 * r + 6] != 0.0;
  }
  send_count_.assign(static_cast<std::size_t>(size_), 0);
  send_offset_.assign(static_cast<std::size_t>(size_), 0);
  recv_count_.assign(static_cast<std::size_t>(size_), 0);
  recv_offset_.assign(static_cast<std::size_t>(size_), 0);
}

ParticleDistribution::~ParticleDistribution() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

bool ParticleDistribution::any(bool local) const {
  int mine = local ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, comm_);
  return all != 0;
}

void ParticleDistribution::plan(const std::vector<double>& position,
                                const std::vector<double>& radius,
                                const std::vector<std::int64_t>& id) {
  const std::size_t n = radius.size();
  if (position.size() != 3 * n || id.size() != n)
    throw coupling::ProtocolError("particle distribution: " + std::to_string(n) +
                                  " radii but " + std::to_string(position.size()) +
                                  " coordinates and " + std::to_string(id.size()) + " ids");
  n_origin_ = n;
  origin_id_ = id;
  first_dest_.assign(n, -1);
  plan_to_.resize(static_cast<std::size_t>(size_));
  for (auto& t : plan_to_) t.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double* x = &position[3 * i];
    const double r = radius[i];
    for (int q = 0; q < size_; ++q) {
      const RankBox& b = boxes_[static_cast<std::size_t>(q)];
      if (b.empty) continue;
      bool overlap = true;
      for (int k = 0; k < dims_; ++k)
        overlap = overlap && x[k] + r >= b.lo[k] && x[k] - r <= b.hi[k];
      if (!overlap) continue;
      plan_to_[static_cast<std::size_t>(q)].push_back(i);
      if (first_dest_[i] < 0) first_dest_[i] = q;
    }
    if (first_dest_[i] < 0) {
      // Near no rank's cells: its own rank answers (no overlap there either: no drag).
      plan_to_[static_cast<std::size_t>(rank_)].push_back(i);
      first_dest_[i] = rank_;
    }
  }
  send_index_.clear();
  plan_flags_.clear();
  for (int q = 0; q < size_; ++q) {
    const std::vector<std::size_t>& to = plan_to_[static_cast<std::size_t>(q)];
    send_offset_[static_cast<std::size_t>(q)] = static_cast<int>(send_index_.size());
    send_count_[static_cast<std::size_t>(q)] = static_cast<int>(to.size());
    for (const std::size_t i : to) {
      send_index_.push_back(i);
      plan_flags_.push_back(first_dest_[i] == q ? 1.0 : 0.0);
    }
  }
  all_to_all(comm_, plan_flags_, send_count_, send_offset_, recv_count_, recv_offset_,
             plan_got_);
  n_copy_ = plan_got_.size();
  primary_.resize(n_copy_);
  for (std::size_t c = 0; c < n_copy_; ++c) primary_[c] = plan_got_[c] != 0.0 ? 1 : 0;
}

void ParticleDistribution::scale_layout(bool to_copies, int width) const {
  // Origins send send_count_ slots to each rank and receive recv_count_ copies; back the other
  // way round.
  const std::vector<int>& sc = to_copies ? send_count_ : recv_count_;
  const std::vector<int>& so = to_copies ? send_offset_ : recv_offset_;
  const std::vector<int>& rc = to_copies ? recv_count_ : send_count_;
  const std::vector<int>& ro = to_copies ? recv_offset_ : send_offset_;
  const std::size_t p = sc.size();
  wsc_.resize(p);
  wso_.resize(p);
  wrc_.resize(p);
  wro_.resize(p);
  for (std::size_t q = 0; q < p; ++q) {
    wsc_[q] = sc[q] * width;
    wso_[q] = so[q] * width;
    wrc_[q] = rc[q] * width;
    wro_[q] = ro[q] * width;
  }
}

void ParticleDistribution::pack_copies(const double* per_origin, int width) const {
  const std::size_t w = static_cast<std::size_t>(width);
  send_.resize(send_index_.size() * w);
  for (std::size_t s = 0; s < send_index_.size(); ++s)
    for (std::size_t k = 0; k < w; ++k) send_[s * w + k] = per_origin[send_index_[s] * w + k];
}

void ParticleDistribution::send_copies(int width, double* per_copy) const {
  scale_layout(true, width);
  exchange(comm_, send_.data(), send_.size(), wsc_, wso_, per_copy,
           n_copy_ * static_cast<std::size_t>(width), wrc_, wro_);
}

void ParticleDistribution::to_origins(const double* per_copy, int width, double* slots) const {
  // The copies are already in receive order (blocks by origin rank): sent as they are. What
  // comes back from rank q is in the order this rank sent to q: send-slot order.
  const std::size_t w = static_cast<std::size_t>(width);
  scale_layout(false, width);
  exchange(comm_, per_copy, n_copy_ * w, wsc_, wso_, slots, send_index_.size() * w, wrc_, wro_);
}

void ParticleDistribution::forward(const std::vector<double>& per_origin, int width,
                                   std::vector<double>& per_copy) const {
  if (per_origin.size() != n_origin_ * static_cast<std::size_t>(width))
    throw coupling::ProtocolError("particle distribution: " + std::to_string(per_origin.size()) +
                                  " values for " + std::to_string(n_origin_) + " particles of width " +
                                  std::to_string(width));
  pack_copies(per_origin.data(), width);  // before the resize: per_copy may be per_origin
  per_copy.resize(n_copy_ * static_cast<std::size_t>(width));
  send_copies(width, per_copy.data());
}

void ParticleDistribution::combine(double* per_copy, std::size_t n_copies, int width) const {
  if (n_copies != n_copy_)
    throw coupling::ProtocolError("particle distribution: combine of " + std::to_string(n_copies) +
                                  " copies, the plan has " + std::to_string(n_copy_));
  const std::size_t w = static_cast<std::size_t>(width);
  slots_.resize(send_index_.size() * w);
  to_origins(per_copy, width, slots_.data());
  total_.assign(n_origin_ * w, 0.0);
  seen_.assign(n_origin_, 0);
  // Slots in rank order: each particle's partials are summed in destination-rank order,
  // starting from the first one (a single copy keeps its value bit for bit).
  for (std::size_t s = 0; s < send_index_.size(); ++s) {
    const std::size_t i = send_index_[s];
    for (std::size_t k = 0; k < w; ++k) {
      if (seen_[i]) total_[i * w + k] += slots_[s * w + k];
      else total_[i * w + k] = slots_[s * w + k];
    }
    seen_[i] = 1;
  }
  pack_copies(total_.data(), width);
  send_copies(width, per_copy);
}

void ParticleDistribution::from_primary(const std::vector<double>& per_copy, int width,
                                        std::vector<double>& per_origin) const {
  const std::size_t w = static_cast<std::size_t>(width);
  if (per_copy.size() != n_copy_ * w)
    throw coupling::ProtocolError("particle distribution: " + std::to_string(per_copy.size()) +
                                  " values for " + std::to_string(n_copy_) + " copies of width " +
                                  std::to_string(width));
  slots_.resize(send_index_.size() * w);
  to_origins(per_copy.data(), width, slots_.data());  // before per_origin changes (may alias)
  per_origin.assign(n_origin_ * w, 0.0);
  for (int q = 0; q < size_; ++q) {
    const std::size_t b = static_cast<std::size_t>(send_offset_[static_cast<std::size_t>(q)]);
    const std::size_t e = b + static_cast<std::size_t>(send_count_[static_cast<std::size_t>(q)]);
    for (std::size_t s = b; s < e; ++s) {
      const std::size_t i = send_index_[s];
      if (first_dest_[i] != q) continue;
      for (std::size_t k = 0; k < w; ++k) per_origin[i * w + k] = slots_[s * w + k];
    }
  }
}

std::size_t ParticleDistribution::directory_slot(std::int64_t id) const {
  // Fibonacci hashing: the high bits of id × 2^64/φ (consecutive ids spread over the table).
  return static_cast<std::size_t>((static_cast<std::uint64_t>(id) * 0x9E3779B97F4A7C15ull) >>
                                  (64 - directory_bits_));
}

void ParticleDistribution::route_by_id(const std::vector<std::int64_t>& ids,
                                       const std::vector<double>& values, int width,
                                       std::vector<double>& out) const {
  const std::size_t w = static_cast<std::size_t>(width);
  const std::size_t p = static_cast<std::size_t>(size_);
  if (values.size() != ids.size() * w)
    throw coupling::ProtocolError("particle distribution: " + std::to_string(values.size()) +
                                  " values for " + std::to_string(ids.size()) + " ids of width " +
                                  std::to_string(width));
  per_rank_.resize(p);
  // Ids travel as doubles: exact up to 2^53 (LIGGGHTS tags are ints).
  // 1. Register the planned particles (id, origin index) with their directory rank.
  for (auto& b : per_rank_) b.clear();
  for (std::size_t i = 0; i < n_origin_; ++i) {
    auto& b = per_rank_[static_cast<std::size_t>(directory_rank(origin_id_[i], size_))];
    b.push_back(static_cast<double>(origin_id_[i]));
    b.push_back(static_cast<double>(i));
  }
  flatten(per_rank_, rsc_, rso_, flat_);
  all_to_all(comm_, flat_, rsc_, rso_, rrc_, rro_, arrived_);
  // The directory: an open-addressing hash table in a kept vector (std::unordered_map would
  // allocate a node per particle per step; sorting costs more than hashing). Capacity: a power
  // of two at least twice the entries. A second entry for an id is not stored (the first stays).
  long long bad = LLONG_MIN;    // largest unknown id reported
  long long twice = LLONG_MIN;  // largest id planned twice
  const std::size_t entries = arrived_.size() / 2;
  int bits = 4;
  while ((std::size_t{1} << bits) < 2 * entries) ++bits;
  directory_bits_ = bits;
  directory_.assign(std::size_t{1} << bits, Planned{0, -1, 0.0});
  const std::size_t mask = directory_.size() - 1;
  for (int q = 0; q < size_; ++q) {
    const auto qq = static_cast<std::size_t>(q);
    for (int j = rro_[qq]; j < rro_[qq] + rrc_[qq]; j += 2) {
      const auto pid = static_cast<std::int64_t>(arrived_[static_cast<std::size_t>(j)]);
      std::size_t h = directory_slot(pid);
      while (directory_[h].rank >= 0 && directory_[h].id != pid) h = (h + 1) & mask;
      if (directory_[h].rank >= 0) twice = std::max<long long>(twice, pid);
      else directory_[h] = {pid, q, arrived_[static_cast<std::size_t>(j) + 1]};
    }
  }
  // 2. Send the reports to the directory.
  for (auto& b : per_rank_) b.clear();
  for (std::size_t j = 0; j < ids.size(); ++j) {
    auto& b = per_rank_[static_cast<std::size_t>(directory_rank(ids[j], size_))];
    b.push_back(static_cast<double>(ids[j]));
    b.insert(b.end(), values.begin() + static_cast<std::ptrdiff_t>(j * w),
             values.begin() + static_cast<std::ptrdiff_t>((j + 1) * w));
  }
  flatten(per_rank_, rsc_, rso_, flat_);
  all_to_all(comm_, flat_, rsc_, rso_, rrc_, rro_, arrived_);
  // 3. Forward each report to its particle's origin, in arrival order.
  for (auto& b : per_rank_) b.clear();
  for (std::size_t j = 0; j < arrived_.size(); j += 1 + w) {
    const auto pid = static_cast<std::int64_t>(arrived_[j]);
    std::size_t h = directory_slot(pid);
    while (directory_[h].rank >= 0 && directory_[h].id != pid) h = (h + 1) & mask;
    const Planned& it = directory_[h];
    if (it.rank < 0) {
      bad = std::max<long long>(bad, pid);
      continue;
    }
    auto& b = per_rank_[static_cast<std::size_t>(it.rank)];
    b.push_back(it.index);
    b.insert(b.end(), arrived_.begin() + static_cast<std::ptrdiff_t>(j + 1),
             arrived_.begin() + static_cast<std::ptrdiff_t>(j + 1 + w));
  }
  long long local[2] = {bad, twice}, global[2];
  MPI_Allreduce(local, global, 2, MPI_LONG_LONG, MPI_MAX, comm_);
  const long long bad_all = global[0];
  if (global[1] != LLONG_MIN)
    throw coupling::ProtocolError("particle id " + std::to_string(global[1]) +
                                  " twice in one particle state");
  if (bad_all != LLONG_MIN)
    throw coupling::ProtocolError("momentum for particle id " + std::to_string(bad_all) +
                                  ", which was not in the coupling step's state");
  flatten(per_rank_, rsc_, rso_, flat_);
  all_to_all(comm_, flat_, rsc_, rso_, rrc_, rro_, arrived_);
  // Zero, then += in arrival order (the socket source sums a reply the same way).
  out.assign(n_origin_ * w, 0.0);
  for (std::size_t j = 0; j < arrived_.size(); j += 1 + w) {
    const auto i = static_cast<std::size_t>(arrived_[j]);
    for (std::size_t k = 0; k < w; ++k) out[i * w + k] += arrived_[j + 1 + k];
  }
}

}  // namespace foam
}  // namespace pcdd
