#include "pcdd/foam/particle_distribution.hpp"

#include <algorithm>
#include <climits>
#include <string>
#include <unordered_map>

#include "pcdd/coupling/coupling_error.hpp"

namespace pcdd {
namespace foam {

namespace {

// Sends block r of `send` (send_count[r] numbers from send_offset[r]) to rank r; returns what
// arrived, blocks in rank order, with their counts/offsets.
std::vector<double> all_to_all(MPI_Comm comm, const std::vector<double>& send,
                               const std::vector<int>& send_count,
                               const std::vector<int>& send_offset, std::vector<int>& recv_count,
                               std::vector<int>& recv_offset) {
  const std::size_t p = send_count.size();
  recv_count.assign(p, 0);
  recv_offset.assign(p, 0);
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);
  int total = 0;
  for (std::size_t r = 0; r < p; ++r) {
    recv_offset[r] = total;
    total += recv_count[r];
  }
  std::vector<double> recv(static_cast<std::size_t>(total));
  // MPI wants non-null buffers on some implementations even for zero counts.
  double dummy = 0.0;
  MPI_Alltoallv(send.empty() ? &dummy : send.data(), send_count.data(), send_offset.data(),
                MPI_DOUBLE, recv.empty() ? &dummy : recv.data(), recv_count.data(),
                recv_offset.data(), MPI_DOUBLE, comm);
  return recv;
}

// The same when the counts that arrive are known (the plan's): one collective, not two.
std::vector<double> all_to_all_known(MPI_Comm comm, const std::vector<double>& send,
                                     const std::vector<int>& send_count,
                                     const std::vector<int>& send_offset,
                                     const std::vector<int>& recv_count,
                                     const std::vector<int>& recv_offset, std::size_t total) {
  std::vector<double> recv(total);
  double dummy = 0.0;
  MPI_Alltoallv(send.empty() ? &dummy : send.data(), send_count.data(), send_offset.data(),
                MPI_DOUBLE, recv.empty() ? &dummy : recv.data(), recv_count.data(),
                recv_offset.data(), MPI_DOUBLE, comm);
  return recv;
}

// Flattens one vector per destination rank.
std::vector<double> flatten(const std::vector<std::vector<double>>& per_rank,
                            std::vector<int>& count, std::vector<int>& offset) {
  count.assign(per_rank.size(), 0);
  offset.assign(per_rank.size(), 0);
  std::vector<double> out;
  for (std::size_t r = 0; r < per_rank.size(); ++r) {
    offset[r] = static_cast<int>(out.size());
    count[r] = static_cast<int>(per_rank[r].size());
    out.insert(out.end(), per_rank[r].begin(), per_rank[r].end());
  }
  return out;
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
  std::vector<std::vector<std::size_t>> to(static_cast<std::size_t>(size_));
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
      to[static_cast<std::size_t>(q)].push_back(i);
      if (first_dest_[i] < 0) first_dest_[i] = q;
    }
    if (first_dest_[i] < 0) {
      // Near no rank's cells: its own rank answers (no overlap there either: no drag).
      to[static_cast<std::size_t>(rank_)].push_back(i);
      first_dest_[i] = rank_;
    }
  }
  send_index_.clear();
  std::vector<double> flags;
  for (int q = 0; q < size_; ++q) {
    send_offset_[static_cast<std::size_t>(q)] = static_cast<int>(send_index_.size());
    send_count_[static_cast<std::size_t>(q)] = static_cast<int>(to[static_cast<std::size_t>(q)].size());
    for (const std::size_t i : to[static_cast<std::size_t>(q)]) {
      send_index_.push_back(i);
      flags.push_back(first_dest_[i] == q ? 1.0 : 0.0);
    }
  }
  const std::vector<double> got =
      all_to_all(comm_, flags, send_count_, send_offset_, recv_count_, recv_offset_);
  n_copy_ = got.size();
  primary_.resize(n_copy_);
  for (std::size_t c = 0; c < n_copy_; ++c) primary_[c] = got[c] != 0.0 ? 1 : 0;
}

std::vector<double> ParticleDistribution::to_copies(const std::vector<double>& per_origin,
                                                    int width) const {
  const std::size_t w = static_cast<std::size_t>(width);
  std::vector<double> send(send_index_.size() * w);
  for (std::size_t s = 0; s < send_index_.size(); ++s)
    for (std::size_t k = 0; k < w; ++k) send[s * w + k] = per_origin[send_index_[s] * w + k];
  std::vector<int> sc(send_count_), so(send_offset_), rc(recv_count_), ro(recv_offset_);
  for (std::size_t q = 0; q < sc.size(); ++q) {
    sc[q] *= width;
    so[q] *= width;
    rc[q] *= width;
    ro[q] *= width;
  }
  return all_to_all_known(comm_, send, sc, so, rc, ro, n_copy_ * w);
}

std::vector<double> ParticleDistribution::to_origins(const double* per_copy, int width) const {
  const std::size_t w = static_cast<std::size_t>(width);
  std::vector<double> send(per_copy, per_copy + n_copy_ * w);
  std::vector<int> sc(recv_count_), so(recv_offset_), rc(send_count_), ro(send_offset_);
  for (std::size_t q = 0; q < sc.size(); ++q) {
    sc[q] *= width;
    so[q] *= width;
    rc[q] *= width;
    ro[q] *= width;
  }
  // What comes back from rank q is in the order this rank sent to q: send-slot order.
  return all_to_all_known(comm_, send, sc, so, rc, ro, send_index_.size() * w);
}

std::vector<double> ParticleDistribution::forward(const std::vector<double>& per_origin,
                                                  int width) const {
  if (per_origin.size() != n_origin_ * static_cast<std::size_t>(width))
    throw coupling::ProtocolError("particle distribution: " + std::to_string(per_origin.size()) +
                                  " values for " + std::to_string(n_origin_) + " particles of width " +
                                  std::to_string(width));
  return to_copies(per_origin, width);
}

void ParticleDistribution::combine(double* per_copy, std::size_t n_copies, int width) const {
  if (n_copies != n_copy_)
    throw coupling::ProtocolError("particle distribution: combine of " + std::to_string(n_copies) +
                                  " copies, the plan has " + std::to_string(n_copy_));
  const std::size_t w = static_cast<std::size_t>(width);
  const std::vector<double> partial = to_origins(per_copy, width);
  std::vector<double> total(n_origin_ * w, 0.0);
  std::vector<char> seen(n_origin_, 0);
  // Slots in rank order: each particle's partials are summed in destination-rank order,
  // starting from the first one (a single copy keeps its value bit for bit).
  for (std::size_t s = 0; s < send_index_.size(); ++s) {
    const std::size_t i = send_index_[s];
    for (std::size_t k = 0; k < w; ++k) {
      if (seen[i]) total[i * w + k] += partial[s * w + k];
      else total[i * w + k] = partial[s * w + k];
    }
    seen[i] = 1;
  }
  const std::vector<double> back = to_copies(total, width);
  std::copy(back.begin(), back.end(), per_copy);
}

std::vector<double> ParticleDistribution::from_primary(const std::vector<double>& per_copy,
                                                       int width) const {
  const std::size_t w = static_cast<std::size_t>(width);
  if (per_copy.size() != n_copy_ * w)
    throw coupling::ProtocolError("particle distribution: " + std::to_string(per_copy.size()) +
                                  " values for " + std::to_string(n_copy_) + " copies of width " +
                                  std::to_string(width));
  const std::vector<double> back = to_origins(per_copy.data(), width);
  std::vector<double> out(n_origin_ * w, 0.0);
  for (int q = 0; q < size_; ++q) {
    const std::size_t b = static_cast<std::size_t>(send_offset_[static_cast<std::size_t>(q)]);
    const std::size_t e = b + static_cast<std::size_t>(send_count_[static_cast<std::size_t>(q)]);
    for (std::size_t s = b; s < e; ++s) {
      const std::size_t i = send_index_[s];
      if (first_dest_[i] != q) continue;
      for (std::size_t k = 0; k < w; ++k) out[i * w + k] = back[s * w + k];
    }
  }
  return out;
}

std::vector<double> ParticleDistribution::route_by_id(const std::vector<std::int64_t>& ids,
                                                      const std::vector<double>& values,
                                                      int width) const {
  const std::size_t w = static_cast<std::size_t>(width);
  const std::size_t p = static_cast<std::size_t>(size_);
  if (values.size() != ids.size() * w)
    throw coupling::ProtocolError("particle distribution: " + std::to_string(values.size()) +
                                  " values for " + std::to_string(ids.size()) + " ids of width " +
                                  std::to_string(width));
  // Ids travel as doubles: exact up to 2^53 (LIGGGHTS tags are ints).
  // 1. Register the planned particles (id, origin index) with their directory rank.
  std::vector<std::vector<double>> reg(p);
  for (std::size_t i = 0; i < n_origin_; ++i) {
    auto& b = reg[static_cast<std::size_t>(directory_rank(origin_id_[i], size_))];
    b.push_back(static_cast<double>(origin_id_[i]));
    b.push_back(static_cast<double>(i));
  }
  std::vector<int> sc, so, rc, ro;
  std::vector<double> flat = flatten(reg, sc, so);
  const std::vector<double> registered = all_to_all(comm_, flat, sc, so, rc, ro);
  std::unordered_map<std::int64_t, std::pair<int, double>> where;
  long long bad = LLONG_MIN;  // largest unknown id reported
  long long twice = LLONG_MIN;  // largest id planned twice
  for (int q = 0; q < size_; ++q) {
    for (int j = ro[static_cast<std::size_t>(q)]; j < ro[static_cast<std::size_t>(q)] + rc[static_cast<std::size_t>(q)]; j += 2) {
      const auto pid = static_cast<std::int64_t>(registered[static_cast<std::size_t>(j)]);
      if (!where.emplace(pid, std::make_pair(q, registered[static_cast<std::size_t>(j) + 1])).second) {
        twice = std::max<long long>(twice, pid);
      }
    }
  }
  // 2. Send the reports to the directory.
  std::vector<std::vector<double>> rep(p);
  for (std::size_t j = 0; j < ids.size(); ++j) {
    auto& b = rep[static_cast<std::size_t>(directory_rank(ids[j], size_))];
    b.push_back(static_cast<double>(ids[j]));
    b.insert(b.end(), values.begin() + static_cast<std::ptrdiff_t>(j * w),
             values.begin() + static_cast<std::ptrdiff_t>((j + 1) * w));
  }
  flat = flatten(rep, sc, so);
  const std::vector<double> reports = all_to_all(comm_, flat, sc, so, rc, ro);
  // 3. Forward each report to its particle's origin, in arrival order.
  std::vector<std::vector<double>> fwd(p);
  for (std::size_t j = 0; j < reports.size(); j += 1 + w) {
    const auto pid = static_cast<std::int64_t>(reports[j]);
    const auto it = where.find(pid);
    if (it == where.end()) {
      bad = std::max<long long>(bad, pid);
      continue;
    }
    auto& b = fwd[static_cast<std::size_t>(it->second.first)];
    b.push_back(it->second.second);
    b.insert(b.end(), reports.begin() + static_cast<std::ptrdiff_t>(j + 1),
             reports.begin() + static_cast<std::ptrdiff_t>(j + 1 + w));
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
  flat = flatten(fwd, sc, so);
  const std::vector<double> arrived = all_to_all(comm_, flat, sc, so, rc, ro);
  // Zero, then += in arrival order (the socket source sums a reply the same way).
  std::vector<double> out(n_origin_ * w, 0.0);
  for (std::size_t j = 0; j < arrived.size(); j += 1 + w) {
    const auto i = static_cast<std::size_t>(arrived[j]);
    for (std::size_t k = 0; k < w; ++k) out[i * w + k] += arrived[j + 1 + k];
  }
  return out;
}

}  // namespace foam
}  // namespace pcdd
